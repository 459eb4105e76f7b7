#include "valvesph/metrics/time_series.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::metrics {

namespace {

Node interpolated(const std::vector<double>& times, double t) {
  auto it = std::lower_bound(times.begin(), times.end(), t);
  size_t k1 = static_cast<size_t>(it - times.begin());
  if (k1 < times.size() && times[k1] == t) return {t, k1, k1, 0.0};
  size_t k0 = k1 - 1;
  return {t, k0, k1, (t - times[k0]) / (times[k1] - times[k0])};
}

}  // namespace

std::vector<Node> window_nodes(const std::vector<double>& times, double t0, double t1) {
  VSPH_CHECK(!times.empty(), "window [" << t0 << ", " << t1 << "] s: no saved times");
  VSPH_CHECK(t1 > t0, "window [" << t0 << ", " << t1 << "] s is empty");
  // A tolerance of 1e-9 of the span absorbs output-time rounding.
  double tol = 1e-9 * std::max(1.0, std::abs(times.back()));
  VSPH_CHECK(t0 >= times.front() - tol && t1 <= times.back() + tol,
             "cycle [" << t0 << ", " << t1 << "] s is not inside the simulated time ["
                       << times.front() << ", " << times.back() << "] s");
  t0 = std::max(t0, times.front());
  t1 = std::min(t1, times.back());
  std::vector<Node> nodes{interpolated(times, t0)};
  for (size_t k = 0; k < times.size(); ++k)
    if (times[k] > t0 && times[k] < t1) nodes.push_back({times[k], k, k, 0.0});
  nodes.push_back(interpolated(times, t1));
  return nodes;
}

std::vector<double> at_nodes(const std::vector<Node>& nodes, const std::vector<double>& s) {
  std::vector<double> v;
  v.reserve(nodes.size());
  for (const Node& n : nodes) v.push_back((1.0 - n.a) * s.at(n.k0) + n.a * s.at(n.k1));
  return v;
}

double trapezoid(const std::vector<double>& t, const std::vector<double>& v) {
  VSPH_CHECK(t.size() == v.size(),
             "trapezoid: " << t.size() << " times, " << v.size() << " values");
  double s = 0.0;
  for (size_t i = 0; i + 1 < t.size(); ++i) s += (t[i + 1] - t[i]) * 0.5 * (v[i] + v[i + 1]);
  return s;
}

std::vector<double> node_times(const std::vector<Node>& nodes) {
  std::vector<double> t;
  for (const Node& n : nodes) t.push_back(n.t);
  return t;
}

std::optional<double> first_crossing(const std::vector<double>& t, const std::vector<double>& v,
                                     double level, bool rising) {
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    bool cross = rising ? (v[i] < level && v[i + 1] >= level) : (v[i] > level && v[i + 1] <= level);
    if (cross) return t[i] + (level - v[i]) / (v[i + 1] - v[i]) * (t[i + 1] - t[i]);
  }
  return std::nullopt;
}

std::vector<double> crossings(const std::vector<double>& t, const std::vector<double>& v,
                              double level) {
  std::vector<double> out;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    const double a = v[i] - level, b = v[i + 1] - level;
    if ((a < 0 && b >= 0) || (a > 0 && b <= 0))
      out.push_back(t[i] + a / (a - b) * (t[i + 1] - t[i]));
  }
  return out;
}

double value_at(const std::vector<double>& t, const std::vector<double>& v, double at) {
  VSPH_CHECK(!t.empty() && t.size() == v.size(),
             "value_at: " << t.size() << " times, " << v.size() << " values");
  if (at <= t.front()) return v.front();
  if (at >= t.back()) return v.back();
  const size_t k = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin());
  const double a = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - a) * v[k - 1] + a * v[k];
}

double part_integral(const std::vector<double>& t, const std::vector<double>& v, int sign,
                     const std::vector<double>& breaks, const std::function<bool(double)>& keep) {
  std::vector<double> cuts = t;
  for (double c : crossings(t, v, 0.0)) cuts.push_back(c);
  for (double c : breaks)
    if (c > t.front() && c < t.back()) cuts.push_back(c);
  std::sort(cuts.begin(), cuts.end());
  double s = 0.0;
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (b <= a || (keep && !keep(0.5 * (a + b)))) continue;
    // No zero crossing inside [a, b]: the part is linear there, or zero.
    const double va = sign * value_at(t, v, a), vb = sign * value_at(t, v, b);
    if (va + vb > 0) s += (b - a) * 0.5 * (std::max(va, 0.0) + std::max(vb, 0.0));
  }
  return s;
}

size_t argmax(const std::vector<double>& v) {
  VSPH_CHECK(!v.empty(), "maximum of an empty series");
  return static_cast<size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}

size_t nearest_index(const std::vector<double>& times, double t) {
  VSPH_CHECK(!times.empty(), "no saved times");
  size_t best = 0;
  for (size_t k = 1; k < times.size(); ++k)
    if (std::abs(times[k] - t) < std::abs(times[best] - t)) best = k;
  return best;
}

}  // namespace vsph::metrics
