// The list of metrics a run produces (metrics.json): each with value, unit, one-line
// definition and the time it refers to, or not_computed with the reason.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"

namespace vsph::metrics {

struct Metric {
  std::string name, group, unit, definition;
  json value;                                       // number, list or null
  std::optional<double> time;                       // s, the instant it refers to
  std::optional<std::pair<double, double>> window;  // s, the cycle it integrates over
  std::string status = "ok";
  std::string reason;
  std::string region;  // where a maximum sits (optional)
  json to_json() const;
};

/// A metric declared before it is computed (so a failure can still list it).
Metric declare(std::string name, std::string group, std::string unit, std::string definition);

class MetricSheet {
 public:
  void add(Metric m);
  /// Runs `compute`, which returns finished metrics; if it throws vsph::Error, each metric of
  /// `expected` is recorded as not_computed with "<name>: <error>" and one line is logged.
  void attempt(const std::vector<Metric>& expected,
               const std::function<std::vector<Metric>()>& compute);
  /// Records `expected` as not computed for `reason`.
  void fail(const std::vector<Metric>& expected, const std::string& reason);
  size_t ok_count() const;
  size_t missing_count() const;
  const std::vector<Metric>& all() const { return metrics_; }
  const Metric* find(const std::string& name) const;
  json to_json(const std::string& case_id, const std::string& scenario) const;

 private:
  std::vector<Metric> metrics_;
};

}  // namespace vsph::metrics
