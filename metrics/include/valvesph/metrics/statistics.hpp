// Descriptive statistics of per-particle values (mean, median, 95th percentile, maximum).
#pragma once
#include <cstddef>
#include <vector>

namespace vsph::metrics {

struct Summary {
  size_t count = 0;
  double mean = 0, median = 0, p95 = 0, max = 0;
  size_t argmax = 0;  // index (into the input) of the maximum
};

/// Percentile q in [0, 100] by linear interpolation between order statistics (Hyndman & Fan
/// 1996 definition 7); `sorted` ascending, not empty.
double percentile_sorted(const std::vector<double>& sorted, double q);

/// Summary of the values; throws if empty.
Summary summarize(const std::vector<double>& values);

/// Weighted mean sum(w v) / sum(w); throws if the weights sum to zero.
double weighted_mean(const std::vector<double>& v, const std::vector<double>& w);

}  // namespace vsph::metrics
