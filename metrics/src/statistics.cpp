#include "valvesph/metrics/statistics.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::metrics {

double percentile_sorted(const std::vector<double>& s, double q) {
  VSPH_CHECK(!s.empty(), "percentile of no values");
  // Hyndman & Fan (1996) type 7: h = (n - 1) q / 100, linear between neighbours.
  double h = (static_cast<double>(s.size()) - 1.0) * q / 100.0;
  size_t lo = static_cast<size_t>(std::floor(h));
  size_t hi = std::min(lo + 1, s.size() - 1);
  return s[lo] + (h - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

Summary summarize(const std::vector<double>& values) {
  VSPH_CHECK(!values.empty(), "statistics of no values");
  Summary r;
  r.count = values.size();
  double sum = 0.0;
  for (size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    if (values[i] > values[r.argmax]) r.argmax = i;
  }
  r.mean = sum / static_cast<double>(values.size());
  r.max = values[r.argmax];
  std::vector<double> s = values;
  std::sort(s.begin(), s.end());
  r.median = percentile_sorted(s, 50.0);
  r.p95 = percentile_sorted(s, 95.0);
  return r;
}

double weighted_mean(const std::vector<double>& v, const std::vector<double>& w) {
  VSPH_CHECK(v.size() == w.size(),
             "weighted mean: " << v.size() << " values, " << w.size() << " weights");
  double sw = 0.0, swv = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    sw += w[i];
    swv += w[i] * v[i];
  }
  VSPH_CHECK(sw > 0.0, "weighted mean: weights sum to zero");
  return swv / sw;
}

}  // namespace vsph::metrics
