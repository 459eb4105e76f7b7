// Checkpoints: the whole particle store (every field, internal ones included), the clock and
// the models' states, in one HDF5 file written atomically.
#pragma once
#include <filesystem>

#include "valvesph/core/check.hpp"
#include "valvesph/core/interrupt.hpp"
#include "valvesph/solver/system.hpp"

namespace vsph::solver {

/// A checkpoint (or the results beside it) that cannot be continued: the stage discards the
/// scratch folder with a warning and runs from the beginning.
class UnusableCheckpoint : public Error {
 public:
  using Error::Error;
};

/// Runs `load` (reading a checkpoint and the results to continue); any failure in it becomes
/// UnusableCheckpoint naming `file`.
template <class F>
void load_checkpoint_or_discard(const std::filesystem::path& file, F&& load) {
  try {
    load();
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw UnusableCheckpoint(file.string() + ": " + e.what());
  }
}

/// Throws Interrupted for a run stopped by `sig` at time t (step n) after saving `checkpoint`.
[[noreturn]] void throw_interrupted(int sig, double t, long step,
                                    const std::filesystem::path& checkpoint);

/// The store, clock and model states of `s`, with `run` (the run loop's state).
void write_checkpoint(const std::filesystem::path& path, const System& s,
                      const json& run = json::object());
/// Restores store, clock and model states into `s` (models already added, fields set up);
/// returns the run loop's state saved with them.
json read_checkpoint(const std::filesystem::path& path, System& s);

}  // namespace vsph::solver
