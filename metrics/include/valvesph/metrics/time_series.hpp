// Time integration on unevenly saved output times: a declared window [t0, t1] is resolved into
// nodes (the saved times inside it plus its two ends, interpolated linearly), and quantities
// are integrated with the trapezoid rule on those nodes, so each sample weighs by its spacing.
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace vsph::metrics {

/// A node of a window: value = (1 - a) * sample[k0] + a * sample[k1].
struct Node {
  double t = 0;
  size_t k0 = 0, k1 = 0;
  double a = 0;
};

/// Nodes of [t0, t1] on the saved times (ascending); throws naming the window and the
/// simulated span when the window is not inside [times.front(), times.back()].
std::vector<Node> window_nodes(const std::vector<double>& times, double t0, double t1);

/// Samples of a scalar series at the nodes.
std::vector<double> at_nodes(const std::vector<Node>& nodes, const std::vector<double>& series);

/// Trapezoid rule: sum (t[i+1] - t[i]) (v[i] + v[i+1]) / 2.
double trapezoid(const std::vector<double>& t, const std::vector<double>& v);

/// Times of the nodes.
std::vector<double> node_times(const std::vector<Node>& nodes);

/// First time in the piecewise-linear series where it crosses `level` upwards (rising) or
/// downwards (falling), interpolated; nullopt if it never does.
std::optional<double> first_crossing(const std::vector<double>& t, const std::vector<double>& v,
                                     double level, bool rising);

/// Every time the piecewise-linear series crosses `level` (either way), interpolated, ascending.
std::vector<double> crossings(const std::vector<double>& t, const std::vector<double>& v,
                              double level);

/// The piecewise-linear series at time `at` (clamped to its ends).
double value_at(const std::vector<double>& t, const std::vector<double>& v, double at);

/// Integral of the series' positive part (sign +1: max(v, 0)) or negative part (-1: max(-v, 0))
/// over [t.front(), t.back()], exact for the piecewise-linear series: the intervals are split at
/// its zero crossings and at `breaks`, and only pieces whose midpoint m has keep(m) count.
double part_integral(const std::vector<double>& t, const std::vector<double>& v, int sign,
                     const std::vector<double>& breaks = {},
                     const std::function<bool(double)>& keep = {});

/// Index of the sample with the largest value (first one if tied); throws if empty.
size_t argmax(const std::vector<double>& v);

/// Index of the saved time nearest to t.
size_t nearest_index(const std::vector<double>& times, double t);

}  // namespace vsph::metrics
