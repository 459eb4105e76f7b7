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
  std::string quantity;               // "aortic valve area"
  std::string scenario;               // the case scenario it applies to
  std::string name_regex;             // matched against the lower-case metric name
  std::string unit;                   // unit of the band limits
  std::vector<Band> bands;            // ascending, contiguous
  std::string source;                 // guideline or paper
  bool needs_valve = false;           // a valve grade (stenosis): meaningless without a valve
  std::string valve_kind = "native";  // with needs_valve: the valve it grades ("mechanical")
};

struct Grade {
  const ReferenceRange* range = nullptr;
  std::string band;  // the band's label
  bool flagged = false;
  std::string range_text;          // e.g. "normal 3-4 cm^2; severe < 1.0 cm^2"
  const Band* band_ref = nullptr;  // the band (nullptr: outside every band)
};

/// "primary" or "secondary": which mitral regurgitant orifice grading applies.
const std::vector<ReferenceRange>& reference_ranges(const std::string& mr_etiology);

/// What a case offers the grading: every range needs a whole simulated cycle (peak systole,
/// cycle means); stenosis ranges need a valve as well, and grade only their kind of valve.
struct Applicability {
  bool whole_cycle = true;
  bool valve = true;
  std::string valve_kind = "native";  // "native" or "mechanical"
};

/// The range matching a metric by name, scenario, valve kind (for ranges that need a valve)
/// and a convertible unit (nullptr: none).
const ReferenceRange* matching_range(const Metric& m, const std::string& scenario,
                                     const std::string& mr_etiology,
                                     const std::string& valve_kind = "native");

/// Whether a range belongs to a case's grading (its scenario; a valve range: the case's valve).
bool range_applies(const ReferenceRange& r, const std::string& scenario, const Applicability& a);

/// The grade of a scalar metric, or nullopt when no guideline range applies (no match, not a
/// number, a unit that cannot be converted to the range's unit, or a range the case does not
/// offer what it needs for: `a`).
std::optional<Grade> grade_metric(const Metric& m, const std::string& scenario,
                                  const std::string& mr_etiology, const Applicability& a = {});

/// Why a matching range does not grade this case ("" when it does or when none matches).
std::string why_not_graded(const Metric& m, const std::string& scenario,
                           const std::string& mr_etiology, const Applicability& a);

/// A band's limits in `unit` as a report reads them: "< 20 mm^2", "20-40 mm^2", ">= 40 mm^2".
std::string band_limits(const ReferenceRange& r, const Band& b, const std::string& unit);

/// `v` in unit `from` converted to `to` (nullopt when not convertible).
std::optional<double> convert_unit(double v, const std::string& from, const std::string& to);

/// A compact text of a range's bands in its unit.
std::string describe_range(const ReferenceRange& r);

}  // namespace vsph::reports
