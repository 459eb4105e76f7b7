// Clinical reference ranges a guideline gives for a metric (aortic valve area, mean gradient
// and jet velocity; mitral effective regurgitant orifice area; TAWSS, OSI, ECAP), and the
// grade of a value against them. Metrics are matched by name pattern, scenario and unit.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "valvesph/reports/metrics_data.hpp"

namespace vsph::reports {

/// One grade: values in [lo, hi) get `label`; `flagged` when the grade is outside normal.
struct Band {
  double lo, hi;
  std::string label;
  bool flagged;
};

struct ReferenceRange {
  std::string quantity;     // "aortic valve area"
  std::string scenario;     // the case scenario it applies to
  std::string name_regex;   // matched against the lower-case metric name
  std::string unit;         // unit of the band limits
  std::vector<Band> bands;  // ascending, contiguous
  std::string source;       // guideline or paper
};

struct Grade {
  const ReferenceRange* range = nullptr;
  std::string band;  // the band's label
  bool flagged = false;
  std::string range_text;  // e.g. "normal 3-4 cm^2; severe < 1.0 cm^2"
};

/// "primary" or "secondary": which mitral regurgitant orifice grading applies.
const std::vector<ReferenceRange>& reference_ranges(const std::string& mr_etiology);

/// The grade of a scalar metric, or nullopt when no guideline range applies (no match, not a
/// number, or a unit that cannot be converted to the range's unit).
std::optional<Grade> grade_metric(const Metric& m, const std::string& scenario,
                                  const std::string& mr_etiology);

/// A compact text of a range's bands in its unit.
std::string describe_range(const ReferenceRange& r);

}  // namespace vsph::reports
