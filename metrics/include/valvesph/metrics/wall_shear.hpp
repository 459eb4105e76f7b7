// Wall-shear indices of one wall particle over a cycle, from its WSS vector history.
#pragma once
#include <vector>

#include "valvesph/metrics/stress.hpp"
#include "valvesph/metrics/time_series.hpp"

namespace vsph::metrics {

struct WssIndices {
  double tawss = 0;  // Pa
  double osi = 0;    // 1
  double ecap = 0;   // 1/Pa
  double rrt = 0;    // 1/Pa
};

/// Indices from the WSS vectors at the saved steps (`history[k]`), integrated over the
/// window nodes with the trapezoid rule (uneven spacing weighs each sample by its interval).
WssIndices wss_indices(const std::vector<Node>& nodes, const std::vector<Vec3>& history);

}  // namespace vsph::metrics
