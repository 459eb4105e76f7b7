// What a case offers its report: the simulated time span against the metrics stage's cardiac
// cycle (a guideline grades values of a whole cycle) and whether there is a valve (a stenosis
// grade needs one).
#pragma once
#include <optional>
#include <string>
#include <utility>

#include "valvesph/reports/case_data.hpp"
#include "valvesph/reports/reference_ranges.hpp"

namespace vsph::reports {

struct CaseContext {
  std::optional<std::pair<double, double>> simulated;  // first and last result time (s)
  std::optional<double> cycle_start, cycle_period;     // the metrics stage's cycle (s)
  bool whole_cycle = false;                            // the simulated span holds the whole cycle
  bool valve = false;                                  // mitral leaflets, or an aortic valve body
  std::string valve_kind = "native";                   // "mechanical": a mechanical aortic valve
  std::string window_note;  // one line for the top of the report when !whole_cycle
  double spacing_mm = 1.0;  // the particles stage's spacing (1 mm when not known)
  Applicability applicability() const { return {whole_cycle, valve, valve_kind}; }
};

/// From curves.csv (else solver/results.h5) times, the metrics manifest's cycle_start and
/// cycle_period, and the particles manifest (spacing, valve and its kind) or the valve metrics.
CaseContext case_context(const CaseData& c);

}  // namespace vsph::reports
