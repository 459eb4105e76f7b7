// Sections of the per-patient report (internal to the reports library).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "valvesph/reports/case_context.hpp"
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
  CaseContext ctx = {};  // simulated window against the cycle, valve present
  /// What was not computed or not shown, and why (the report's one appendix): {what, why}.
  std::vector<std::pair<std::string, std::string>> appendix = {};
  std::vector<Picture> pictures = {};   // rendered pictures (the findings take one)
  std::string key_picture = {};         // name of the picture shown with the findings
  json colour_ranges = json::object();  // picture -> its colour range and field statistics
  ReportOutput out = {};
  int figure_count = 0;
  /// Adds an SVG figure (inline + figures/<name>.svg) and returns its HTML.
  std::string svg_figure(const std::string& name, const std::string& svg,
                         const std::string& caption);
};

std::string findings_section(ReportBuild& b);
/// The aortic FSI paper's published valve values beside this case's (a table for the findings).
std::string paper_comparison(const ReportBuild& b);
std::string metrics_section(ReportBuild& b);
std::string appendix_section(ReportBuild& b);
/// Renders the pictures into b.pictures (before the findings pick one).
void render_report_pictures(ReportBuild& b);
std::string curves_section(ReportBuild& b);
std::string stress_section(ReportBuild& b);
std::string pictures_section(ReportBuild& b);
std::string comparison_section(ReportBuild& b);
std::string provenance_section(ReportBuild& b);
std::string warnings_section(ReportBuild& b);

/// A picture's colour range: robust percentiles of its field, and the outliers in words.
constexpr double kColourLow = 0.02, kColourHigh = 0.98;
struct ColourRange {
  double lo = 0, hi = 0;
  std::string caption;
  json summary;
};
ColourRange robust_range(const std::vector<double>& field, const std::string& unit = "kPa");

/// The jet picture (aortic): velocity magnitude on the valve's mid-plane, or why not.
std::optional<PictureSpec> jet_picture(const ReportBuild& b, std::string& why);

/// A rendered picture as an HTML figure.
std::string picture_figure(const ReportBuild& b, const Picture& p);

/// "12.3 mm^2", "30.2 %", "0.45" (unit "1"): a value as a report reads it.
std::string value_with_unit(double v, const std::string& unit);

/// The plot panel a curve belongs to ("Orifice area over time", ...).
std::string curve_panel(const std::string& series_name);

}  // namespace vsph::reports
