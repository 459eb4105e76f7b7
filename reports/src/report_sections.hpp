// Sections of the per-patient report (internal to the reports library).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "valvesph/reports/pictures.hpp"
#include "valvesph/reports/report.hpp"
#include "valvesph/reports/solver_data.hpp"

namespace vsph::reports {

/// Shared state while the sections are written.
struct ReportBuild {
  const CaseData& main;
  const std::vector<CaseData>& compared;
  const ReportOptions& opt;
  std::optional<StepChoice> peak = {};        // peak systole, when leaflet data exist
  std::optional<LeafletState> leaflets = {};  // leaflet state at peak systole
  std::string leaflet_source = {};            // where the leaflet state came from
  std::string solver_note = {};               // why there is no leaflet state
  std::vector<std::string> warnings = {};
  ReportOutput out = {};
  int figure_count = 0;
  /// Adds an SVG figure (inline + figures/<name>.svg) and returns its HTML.
  std::string svg_figure(const std::string& name, const std::string& svg,
                         const std::string& caption);
};

std::string metrics_section(ReportBuild& b);
std::string missing_section(ReportBuild& b);
std::string curves_section(ReportBuild& b);
std::string stress_section(ReportBuild& b);
std::string pictures_section(ReportBuild& b);
std::string comparison_section(ReportBuild& b);
std::string provenance_section(ReportBuild& b);
std::string warnings_section(ReportBuild& b);

/// The plot panel a curve belongs to ("Orifice area over time", ...).
std::string curve_panel(const std::string& series_name);

}  // namespace vsph::reports
