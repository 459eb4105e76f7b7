#include "valvesph/reports/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/process.hpp"

namespace vsph::reports {

namespace {

using V3 = std::array<double, 3>;

V3 normalised(V3 v) {
  double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return n > 0 ? V3{v[0] / n, v[1] / n, v[2] / n} : v;
}
V3 cross(V3 a, V3 b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Log text without terminal colour sequences and control characters, on one line.
std::string printable(const std::string& s) {
  std::string o;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\x1b') {
      while (i < s.size() && !std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
      continue;
    }
    o += static_cast<unsigned char>(s[i]) < 0x20 ? ' ' : s[i];
  }
  return o;
}

}  // namespace

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  double h = (v.size() - 1) * q;
  size_t i = static_cast<size_t>(std::floor(h));
  return i + 1 < v.size() ? v[i] + (h - i) * (v[i + 1] - v[i]) : v[i];
}

std::vector<View> anatomical_views(const std::string& scenario,
                                   const std::optional<V3>& valve_axis) {
  const V3 anterior{0, -1, 0}, superior{0, 0, 1}, left{1, 0, 0};  // LPS
  if (scenario == "aortic_fsi")
    return {{"anterior view", anterior, superior}, {"left lateral view", left, superior}};
  if (!valve_axis)
    return {{"superior view (no valve axis recorded)", superior, anterior},
            {"anterior view", anterior, superior}};
  // valve_axis points from the atrium to the ventricle: the atrial view looks along it.
  V3 axis = normalised(*valve_axis);
  V3 to_cam{-axis[0], -axis[1], -axis[2]};
  V3 up{anterior[0] - dot(anterior, axis) * axis[0], anterior[1] - dot(anterior, axis) * axis[1],
        anterior[2] - dot(anterior, axis) * axis[2]};
  if (dot(up, up) < 1e-6) up = superior;
  up = normalised(up);
  return {{"atrial (surgical) view, anterior up", to_cam, up},
          {"side view, atrium up", normalised(cross(up, axis)), to_cam},
          {"ventricular view, anterior up", axis, up}};
}

void write_legacy_points(const fs::path& file, const std::vector<double>& pts,
                         const std::vector<double>& s) {
  size_t n = s.size();
  VSPH_CHECK(pts.size() == 3 * n, file.string()
                                      << ": " << pts.size() / 3 << " points, " << n << " scalars");
  std::ostringstream o;
  o.precision(9);
  o << "# vtk DataFile Version 3.0\nvalvesph report picture\nASCII\nDATASET POLYDATA\nPOINTS " << n
    << " double\n";
  for (size_t i = 0; i < n; ++i)
    o << pts[3 * i] << " " << pts[3 * i + 1] << " " << pts[3 * i + 2] << "\n";
  o << "VERTICES " << n << " " << 2 * n << "\n";
  for (size_t i = 0; i < n; ++i) o << "1 " << i << "\n";
  o << "POINT_DATA " << n << "\nSCALARS value double 1\nLOOKUP_TABLE default\n";
  for (double v : s) o << (std::isfinite(v) ? v : 0.0) << "\n";
  write_file_atomic(file, o.str());
}

void write_legacy_sheet(const fs::path& file, const SheetPart& p) {
  const size_t n = p.value.size();
  VSPH_CHECK(
      p.chart.size() == 2 * n && p.points_mm.size() == 3 * n && p.reference_mm.size() == 3 * n,
      file.string() << ": sheet arrays of different lengths");
  std::ostringstream o;
  o.precision(9);
  o << "# vtk DataFile Version 3.0\nvalvesph report leaflet sheet\nASCII\nDATASET POLYDATA\n"
    << "POINTS " << n << " double\n";
  for (size_t i = 0; i < n; ++i) o << p.chart[2 * i] << " " << p.chart[2 * i + 1] << " 0\n";
  o << "POINT_DATA " << n << "\nSCALARS value double 1\nLOOKUP_TABLE default\n";
  for (double v : p.value) o << (std::isfinite(v) ? v : 0.0) << "\n";
  for (const auto* a : {&p.points_mm, &p.reference_mm}) {
    o << "VECTORS " << (a == &p.points_mm ? "deformed" : "reference") << " double\n";
    for (size_t i = 0; i < n; ++i)
      o << (*a)[3 * i] << " " << (*a)[3 * i + 1] << " " << (*a)[3 * i + 2] << "\n";
  }
  write_file_atomic(file, o.str());
}

std::vector<Picture> render_pictures(const std::vector<PictureSpec>& specs,
                                     const fs::path& renderer, const fs::path& work_dir, int width,
                                     int height, int timeout_s) {
  std::vector<Picture> out;
  for (const auto& s : specs) out.push_back({s.name, s.title, s.caption, "", ""});
  auto fail_all = [&](const std::string& why) {
    for (auto& p : out)
      if (p.error.empty()) p.error = why;
    return out;
  };
  if (specs.empty()) return out;
  if (renderer.empty() || !fs::exists(renderer))
    return fail_all("the renderer valvesph-render was not found next to valvesph-report");
  fs::create_directories(work_dir);
  std::vector<size_t> todo;
  for (size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].scalars.empty() && specs[i].sheets.empty())
      out[i].error = "no data to draw";
    else
      todo.push_back(i);
  }
  fs::path xvfb;
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    xvfb = find_in_path("xvfb-run");
    if (xvfb.empty())
      return fail_all("no X display (DISPLAY unset) and xvfb-run not found (Debian package xvfb)");
  }
  // A second attempt renders what the first left undone (an X server lost mid-way).
  for (int attempt = 0; attempt < 2 && !todo.empty(); ++attempt) {
    json job{{"width", width}, {"height", height}, {"pictures", json::array()}};
    for (size_t i : todo) {
      const auto& s = specs[i];
      json inputs = json::array();
      if (s.sheets.empty()) {
        fs::path data = work_dir / (s.name + ".vtk");
        if (!fs::exists(data)) write_legacy_points(data, s.points_mm, s.scalars);
        inputs.push_back(data.string());
      }
      for (size_t k = 0; k < s.sheets.size(); ++k) {
        fs::path data = work_dir / (s.name + "_part" + std::to_string(k) + ".vtk");
        if (!fs::exists(data)) write_legacy_sheet(data, s.sheets[k]);
        inputs.push_back(data.string());
      }
      job["pictures"].push_back({{"inputs", inputs},
                                 {"kind", !s.sheets.empty()       ? "sheets"
                                          : s.surface_vtp.empty() ? "points"
                                                                  : "surface"},
                                 {"max_edge", s.max_edge_mm},
                                 {"surface", s.surface_vtp.string()},
                                 {"radius", s.surface_radius_mm},
                                 {"output", (work_dir / (s.name + ".png")).string()},
                                 {"title", s.title},
                                 {"scalar_title", s.scalar_title},
                                 {"categorical", s.categorical},
                                 {"range", s.range},
                                 {"direction", s.direction},
                                 {"up", s.up}});
    }
    fs::path job_file = work_dir / "render_job.json", log = work_dir / "render_log.txt";
    fs::path result_file = work_dir / "render_result.json";
    fs::remove(result_file);
    write_file_atomic(job_file, job.dump(2));
    std::vector<std::string> argv{renderer.string(), "--job", job_file.string()};
    if (!xvfb.empty())
      argv.insert(argv.begin(), {xvfb.string(), "-a", "-s", "-screen 0 1280x1024x24"});
    int rc = 127;  // the renderer's exit status (128 + a signal); -1: it ran past timeout_s
    std::string start_error;
    try {
      ProcessResult ran = run_process(argv, log, {.append_log = true, .timeout_s = timeout_s});
      rc = ran.timed_out ? -1 : ran.signal ? 128 + ran.signal : ran.exit_code;
    } catch (const Error& e) {
      start_error = e.what();
    }
    json result = fs::exists(result_file) ? read_json_file(result_file.string()) : json::object();
    std::vector<size_t> left;
    for (size_t i : todo) {
      fs::path png = work_dir / (specs[i].name + ".png");
      auto it = result.find(specs[i].name);
      if (it != result.end() && it->is_string() && !it->get<std::string>().empty()) {
        out[i].error = it->get<std::string>();  // the renderer's own verdict: no retry
      } else if (it != result.end() && fs::exists(png)) {
        out[i].png = read_all(png);
        out[i].error.clear();
      } else {
        std::string tail = start_error.empty() ? printable(read_all(log)) : start_error;
        if (tail.size() > 300) tail = tail.substr(tail.size() - 300);
        out[i].error = rc == -1 ? "the renderer ran past " + std::to_string(timeout_s) + " s"
                                : "the renderer failed (exit " + std::to_string(rc) + "): " + tail;
        left.push_back(i);
      }
    }
    todo = left;
  }
  return out;
}

}  // namespace vsph::reports
