// A small SVG writer for report figures: line plots (time series, several series and cases)
// and box plots (distributions). Output is standalone SVG text, inlined into the HTML.
#pragma once
#include <string>
#include <vector>

namespace vsph::reports {

struct PlotLine {
  std::string label;
  std::vector<double> x, y;  // NaN in y breaks the line
  int style = 0;             // 0 solid, 1 dashed, 2 dotted (for compared cases)
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotLine> lines;
  std::vector<std::pair<double, std::string>> markers;  // vertical lines at x with a label
};

/// One box: five-number summary of a distribution and its sample count.
struct Box {
  std::string label;
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
  size_t n = 0;
};

struct BoxPlot {
  std::string title, y_label;
  std::vector<Box> boxes;
};

/// Statistics per category (for example mean, median, p95 and max stress per region).
struct DotSeries {
  std::string label;
  std::vector<double> values;  // one per category, NaN where absent
};

/// A reference band behind a dot plot (a guideline grade): [lo, hi) in the plot's unit.
struct RefBand {
  double lo, hi;
  std::string label;
  bool flagged;  // outside the normal range (shaded orange; normal: green)
};

struct DotPlot {
  std::string title, y_label;
  std::vector<std::string> categories;
  std::vector<DotSeries> series;
  std::vector<RefBand> bands = {};
};

/// Five-number summary of `values` (sorted copy; NaN ignored); n = 0 when none are finite.
Box summarise(const std::string& label, std::vector<double> values);

/// "Nice" tick positions covering [lo, hi] (about `target` of them).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// Value axis from zero (one baseline for every plot); legend right of the frame.
std::string svg_line_plot(const LinePlot& p, int width = 760, int height = 320);
std::string svg_box_plot(const BoxPlot& p, int width = 640, int height = 320);
/// Legend (series, then bands) right of the frame.
std::string svg_dot_plot(const DotPlot& p, int width = 760, int height = 320);

/// Escapes &, <, >, " and ' for XML text and attributes.
std::string xml_escape(const std::string& s);

}  // namespace vsph::reports
