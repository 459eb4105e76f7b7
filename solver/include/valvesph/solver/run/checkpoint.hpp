// Checkpoints: the whole particle store (every field, internal ones included), the clock and
// the models' states, in one HDF5 file written atomically.
#pragma once
#include <filesystem>

#include "valvesph/solver/system.hpp"

namespace vsph::solver {

void write_checkpoint(const std::filesystem::path& path, const System& s);
/// Restores store, clock and model states into `s` (models already added, fields set up).
void read_checkpoint(const std::filesystem::path& path, System& s);

}  // namespace vsph::solver
