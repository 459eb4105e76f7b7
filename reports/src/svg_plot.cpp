#include "valvesph/reports/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace vsph::reports {

namespace {

// Colour-blind safe palette (Okabe & Ito 2008).
const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                          "#E69F00", "#56B4E9", "#000000", "#F0E442"};
const char* kDash[] = {"", " stroke-dasharray=\"6 4\"", " stroke-dasharray=\"2 3\""};

constexpr int kLegendWidth = 200;  // px right of a line plot's frame

struct Frame {
  int w, h, left = 70, right = 20, top = 34, bottom = 46;
  double x0, x1, y0, y1;
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (w - left - right); }
  double py(double y) const { return h - bottom - (y - y0) / (y1 - y0) * (h - top - bottom); }
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string tick_label(double v, double step) {
  char buf[32];
  double a = std::fabs(v);
  if (a != 0 && (a >= 1e5 || a < 1e-3))
    std::snprintf(buf, sizeof buf, "%.2g", v);
  else {
    int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 6), v);
  }
  return buf;
}

void widen(double& lo, double& hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (hi - lo <= std::fabs(hi) * 1e-12) {
    double d = lo == 0 ? 1.0 : std::fabs(lo) * 0.1;
    lo -= d, hi += d;
  }
}

std::string header(int w, int h, const std::string& title) {
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << w << " " << h << "\" width=\""
    << w << "\" height=\"" << h << "\" role=\"img\" font-family=\"sans-serif\""
    << " font-size=\"12\"><title>" << xml_escape(title) << "</title>"
    << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>"
    << "<text x=\"" << w / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\""
    << " font-weight=\"bold\">" << xml_escape(title) << "</text>";
  return o.str();
}

void axes(std::ostringstream& o, const Frame& f, const std::string& xl, const std::string& yl,
          bool x_ticks) {
  o << "<g stroke=\"#ccc\" stroke-width=\"1\">";
  auto yt = nice_ticks(f.y0, f.y1);
  for (double t : yt)
    o << "<line x1=\"" << f.left << "\" x2=\"" << f.w - f.right << "\" y1=\"" << num(f.py(t))
      << "\" y2=\"" << num(f.py(t)) << "\"/>";
  o << "</g><g font-size=\"11\">";
  double ys = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double t : yt)
    o << "<text x=\"" << f.left - 6 << "\" y=\"" << num(f.py(t) + 4) << "\" text-anchor=\"end\">"
      << tick_label(t, ys) << "</text>";
  if (x_ticks) {
    auto xt = nice_ticks(f.x0, f.x1);
    double xs = xt.size() > 1 ? xt[1] - xt[0] : 1;
    for (double t : xt)
      o << "<text x=\"" << num(f.px(t)) << "\" y=\"" << f.h - f.bottom + 16
        << "\" text-anchor=\"middle\">" << tick_label(t, xs) << "</text>";
  }
  o << "</g><rect x=\"" << f.left << "\" y=\"" << f.top << "\" width=\"" << f.w - f.left - f.right
    << "\" height=\"" << f.h - f.top - f.bottom << "\" fill=\"none\" stroke=\"#333\"/>";
  o << "<text x=\"" << (f.left + f.w - f.right) / 2 << "\" y=\"" << f.h - 8
    << "\" text-anchor=\"middle\">" << xml_escape(xl) << "</text>";
  o << "<text transform=\"translate(16," << (f.top + f.h - f.bottom) / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(yl) << "</text>";
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&#39;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  widen(lo, hi);
  double raw = (hi - lo) / std::max(1, target - 1);
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    t.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

Box summarise(const std::string& label, std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  Box b;
  b.label = label;
  b.n = v.size();
  if (v.empty()) return b;
  std::sort(v.begin(), v.end());
  // Quantiles by linear interpolation between order statistics (Hyndman & Fan 1996, type 7).
  auto q = [&](double p) {
    double h = (v.size() - 1) * p;
    size_t i = static_cast<size_t>(std::floor(h));
    return i + 1 < v.size() ? v[i] + (h - i) * (v[i + 1] - v[i]) : v[i];
  };
  b.min = v.front(), b.q1 = q(0.25), b.median = q(0.5), b.q3 = q(0.75), b.max = v.back();
  return b;
}

std::string svg_line_plot(const LinePlot& p, int width, int height) {
  double inf = std::numeric_limits<double>::infinity();
  Frame f{width, height};
  f.x0 = f.y0 = inf, f.x1 = f.y1 = -inf;
  for (const auto& l : p.lines)
    for (size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
      if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i])) continue;
      f.x0 = std::min(f.x0, l.x[i]), f.x1 = std::max(f.x1, l.x[i]);
      f.y0 = std::min(f.y0, l.y[i]), f.y1 = std::max(f.y1, l.y[i]);
    }
  widen(f.x0, f.x1);
  // One baseline everywhere: the value axis starts at zero (pressures at 0 mmHg, not 70).
  if (std::isfinite(f.y0)) f.y0 = std::min(f.y0, 0.0), f.y1 = std::max(f.y1, 0.0);
  widen(f.y0, f.y1);
  // The legend sits right of the frame, outside the data.
  f.right = kLegendWidth;
  auto yt = nice_ticks(f.y0, f.y1);
  f.y0 = std::min(f.y0, yt.front()), f.y1 = std::max(f.y1, yt.back());
  std::ostringstream o;
  o << header(width, height, p.title);
  axes(o, f, p.x_label, p.y_label, true);
  for (const auto& [x, label] : p.markers) {
    if (x < f.x0 || x > f.x1) continue;
    o << "<line x1=\"" << num(f.px(x)) << "\" x2=\"" << num(f.px(x)) << "\" y1=\"" << f.top
      << "\" y2=\"" << f.h - f.bottom << "\" stroke=\"#888\" stroke-dasharray=\"3 3\"/>"
      << "<text x=\"" << num(f.px(x) + 3) << "\" y=\"" << f.top + 12 << "\" font-size=\"10\""
      << " fill=\"#555\">" << xml_escape(label) << "</text>";
  }
  for (size_t k = 0; k < p.lines.size(); ++k) {
    const auto& l = p.lines[k];
    const char* colour = kColours[k % 8];
    std::string pts;
    auto flush = [&] {
      if (!pts.empty())
        o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.8\""
          << kDash[l.style % 3] << " points=\"" << pts << "\"/>";
      pts.clear();
    };
    for (size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
      if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i])) {
        flush();
        continue;
      }
      pts += (pts.empty() ? "" : " ") + num(f.px(l.x[i])) + "," + num(f.py(l.y[i]));
    }
    flush();
    const int ly = f.top + 10 + static_cast<int>(k) * 14, lx = f.w - f.right + 8;
    std::string label = l.label.size() > 34 ? l.label.substr(0, 33) + "\u2026" : l.label;
    o << "<g class=\"legend\"><line x1=\"" << lx << "\" x2=\"" << lx + 18 << "\" y1=\"" << ly - 4
      << "\" y2=\"" << ly - 4 << "\" stroke=\"" << colour << "\" stroke-width=\"2\""
      << kDash[l.style % 3] << "/><text x=\"" << lx + 22 << "\" y=\"" << ly
      << "\" font-size=\"10\">" << xml_escape(label) << "</text></g>";
  }
  o << "</svg>";
  return o.str();
}

std::string svg_box_plot(const BoxPlot& p, int width, int height) {
  Frame f{width, height};
  f.x0 = 0, f.x1 = std::max<size_t>(1, p.boxes.size());
  f.y0 = std::numeric_limits<double>::infinity(), f.y1 = -f.y0;
  for (const auto& b : p.boxes)
    if (b.n) f.y0 = std::min(f.y0, b.min), f.y1 = std::max(f.y1, b.max);
  if (std::isfinite(f.y0)) f.y0 = std::min(f.y0, 0.0), f.y1 = std::max(f.y1, 0.0);  // baseline
  widen(f.y0, f.y1);
  auto yt = nice_ticks(f.y0, f.y1);
  f.y0 = std::min(f.y0, yt.front()), f.y1 = std::max(f.y1, yt.back());
  std::ostringstream o;
  o << header(width, height, p.title);
  axes(o, f, "", p.y_label, false);
  for (size_t k = 0; k < p.boxes.size(); ++k) {
    const Box& b = p.boxes[k];
    double cx = f.px(k + 0.5), half = std::min(24.0, (f.px(1) - f.px(0)) * 0.3);
    o << "<text x=\"" << num(cx) << "\" y=\"" << f.h - f.bottom + 16
      << "\" text-anchor=\"middle\" font-size=\"11\">" << xml_escape(b.label) << "</text>"
      << "<text x=\"" << num(cx) << "\" y=\"" << f.h - f.bottom + 29
      << "\" text-anchor=\"middle\" font-size=\"9\" fill=\"#555\">n=" << b.n << "</text>";
    if (!b.n) continue;
    const char* c = kColours[k % 8];
    o << "<line x1=\"" << num(cx) << "\" x2=\"" << num(cx) << "\" y1=\"" << num(f.py(b.min))
      << "\" y2=\"" << num(f.py(b.max)) << "\" stroke=\"#333\"/>"
      << "<rect x=\"" << num(cx - half) << "\" y=\"" << num(f.py(b.q3)) << "\" width=\""
      << num(2 * half) << "\" height=\"" << num(std::max(1.0, f.py(b.q1) - f.py(b.q3)))
      << "\" fill=\"" << c << "\" fill-opacity=\"0.35\" stroke=\"" << c << "\"/>"
      << "<line x1=\"" << num(cx - half) << "\" x2=\"" << num(cx + half) << "\" y1=\""
      << num(f.py(b.median)) << "\" y2=\"" << num(f.py(b.median))
      << "\" stroke=\"#000\" stroke-width=\"2\"/>";
  }
  o << "</svg>";
  return o.str();
}

std::string svg_dot_plot(const DotPlot& p, int width, int height) {
  Frame f{width, height};
  f.right = kLegendWidth;
  f.x0 = 0, f.x1 = std::max<size_t>(1, p.categories.size());
  f.y0 = std::numeric_limits<double>::infinity(), f.y1 = -f.y0;
  for (const auto& s : p.series)
    for (double v : s.values)
      if (std::isfinite(v)) f.y0 = std::min(f.y0, v), f.y1 = std::max(f.y1, v);
  if (f.y0 > 0) f.y0 = 0;  // magnitudes: show the zero line
  // The band limits near the data show (a grade's edge within twice the largest value).
  const double reach = std::isfinite(f.y1) ? 2 * std::max(std::fabs(f.y1), std::fabs(f.y0)) : 0;
  for (const auto& b : p.bands)
    for (double e : {b.lo, b.hi})
      if (std::isfinite(e) && std::fabs(e) <= reach)
        f.y0 = std::min(f.y0, e), f.y1 = std::max(f.y1, e);
  widen(f.y0, f.y1);
  auto yt = nice_ticks(f.y0, f.y1);
  f.y0 = std::min(f.y0, yt.front()), f.y1 = std::max(f.y1, yt.back());
  std::ostringstream o;
  o << header(width, height, p.title);
  for (const auto& b : p.bands) {
    const double lo = std::max(b.lo, f.y0), hi = std::min(b.hi, f.y1);
    if (!(hi > lo)) continue;
    o << "<rect class=\"band\" x=\"" << f.left << "\" y=\"" << num(f.py(hi)) << "\" width=\""
      << f.w - f.left - f.right << "\" height=\"" << num(f.py(lo) - f.py(hi)) << "\" fill=\""
      << (b.flagged ? "#D55E00\" fill-opacity=\"0.10" : "#009E73\" fill-opacity=\"0.16") << "\"/>";
  }
  axes(o, f, "", p.y_label, false);
  double step = f.px(1) - f.px(0);
  for (size_t k = 0; k < p.categories.size(); ++k)
    o << "<text x=\"" << num(f.px(k + 0.5)) << "\" y=\"" << f.h - f.bottom + 16
      << "\" text-anchor=\"middle\" font-size=\"11\">" << xml_escape(p.categories[k]) << "</text>";
  const int lx = f.w - f.right + 8;
  int ly = f.top + 10;
  for (size_t j = 0; j < p.series.size(); ++j, ly += 14) {
    const char* c = kColours[j % 8];
    double dx = p.series.size() > 1 ? (j / (p.series.size() - 1.0) - 0.5) * step * 0.5 : 0.0;
    for (size_t k = 0; k < p.categories.size() && k < p.series[j].values.size(); ++k) {
      double v = p.series[j].values[k];
      if (!std::isfinite(v)) continue;
      o << "<circle cx=\"" << num(f.px(k + 0.5) + dx) << "\" cy=\"" << num(f.py(v))
        << "\" r=\"4\" fill=\"" << c << "\"/>";
    }
    o << "<g class=\"legend\"><circle cx=\"" << lx + 4 << "\" cy=\"" << ly - 4
      << "\" r=\"4\" fill=\"" << c << "\"/><text x=\"" << lx + 14 << "\" y=\"" << ly
      << "\" font-size=\"10\">" << xml_escape(p.series[j].label) << "</text></g>";
  }
  for (const auto& b : p.bands) {
    std::string label = b.label.size() > 34 ? b.label.substr(0, 33) + "\u2026" : b.label;
    o << "<g class=\"legend\"><rect x=\"" << lx << "\" y=\"" << ly - 9
      << "\" width=\"10\" height=\"10\" fill=\""
      << (b.flagged ? "#D55E00\" fill-opacity=\"0.3" : "#009E73\" fill-opacity=\"0.4")
      << "\"/><text x=\"" << lx + 14 << "\" y=\"" << ly << "\" font-size=\"10\">"
      << xml_escape(label) << "</text></g>";
    ly += 14;
  }
  o << "</svg>";
  return o.str();
}

}  // namespace vsph::reports
