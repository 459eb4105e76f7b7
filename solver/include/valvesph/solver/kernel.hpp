// The engine's name for the one smoothing kernel (valvesph/core/kernel.hpp).
#pragma once
#include "valvesph/core/kernel.hpp"

namespace vsph::solver {
using vsph::WendlandC2;
}  // namespace vsph::solver
