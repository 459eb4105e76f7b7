// Fluid velocity and pressure sampled along declared polylines (centrelines, radial profiles,
// near-wall lines), averaged over the saved steps of a time window: lines.csv.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "valvesph/metrics/stress.hpp"

namespace vsph::metrics {

struct Line {
  std::string name;
  std::vector<Vec3> vertices;  // m, at least two
  long samples = 101;          // evenly spaced along the polyline, both ends included
  std::optional<std::pair<double, double>> window;  // s; default: the last saved step
};

/// Sample points of a line: `samples` points evenly spaced in arc length.
std::vector<Vec3> line_points(const Line& line);

/// The fluid of one saved step (fluid and buffer bodies together), SI.
struct FluidCloud {
  std::vector<double> position, velocity, volume, pressure;  // pressure empty when not saved
};

/// One line's values at its points for one step.
struct LineValues {
  std::vector<Vec3> velocity;
  std::vector<double> pressure, kernel_sum;  // kernel_sum 0: no fluid within 2h
};

/// Shepard-normalised SPH interpolation (Monaghan 2005, eq. for a field A: A(x) = sum_j V_j A_j
/// W(x - x_j, h) / sum_j V_j W) with the 3-D Wendland C2 kernel of support 2h.
LineValues interpolate(const FluidCloud& fluid, const std::vector<Vec3>& points, double h);

}  // namespace vsph::metrics
