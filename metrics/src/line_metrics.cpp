// metrics.lines: each declared line's time-averaged fluid velocity and pressure -> lines.csv.
#include <cmath>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"
#include "valvesph/metrics/line_probe.hpp"
#include "valvesph/metrics/metrics_stage.hpp"

namespace vsph::metrics {

namespace {

FluidCloud fluid_of(const ResultsData& data, size_t k) {
  ParticleSet set = data.step(k, {"position", "velocity", "volume", "mass", "density", "pressure"});
  FluidCloud f;
  bool pressure = true;
  for (const char* name : {"fluid", "inlet_buffer", "outlet_buffer"})
    if (set.has(name) && !set.body(name).has("pressure")) pressure = false;
  for (const char* name : {"fluid", "inlet_buffer", "outlet_buffer"}) {
    if (!set.has(name)) continue;
    const Body& b = set.body(name);
    VSPH_CHECK(b.has("position") && b.has("velocity") &&
                   (b.has("volume") || (b.has("mass") && b.has("density"))),
               data.file().string() << ": body " << name
                                    << " lacks position, velocity or volume (mass and density), "
                                       "needed for metrics.lines");
    const auto& x = b.at("position").real;
    const auto& v = b.at("velocity").real;
    f.position.insert(f.position.end(), x.begin(), x.end());
    f.velocity.insert(f.velocity.end(), v.begin(), v.end());
    for (size_t i = 0; i < b.count; ++i)
      f.volume.push_back(b.has("volume") ? b.at("volume").real[i]
                                         : b.at("mass").real[i] / b.at("density").real[i]);
    if (pressure) {
      const auto& p = b.at("pressure").real;
      f.pressure.insert(f.pressure.end(), p.begin(), p.end());
    }
  }
  VSPH_CHECK(!f.volume.empty(),
             data.file().string() << ": step " << k << " has no fluid (needed for metrics.lines)");
  return f;
}

// The saved steps inside [t0, t1], or the last one without a window.
std::vector<size_t> window_steps(const std::vector<double>& times, const Line& line) {
  if (!line.window) return {times.size() - 1};
  std::vector<size_t> out;
  const auto [a, b] = *line.window;
  for (size_t k = 0; k < times.size(); ++k)
    if (times[k] >= a - 1e-12 && times[k] <= b + 1e-12) out.push_back(k);
  VSPH_CHECK(!out.empty(), "metrics.lines " << line.name << ".window: no saved step in [" << a
                                            << ", " << b << "] s (saved: " << times.front()
                                            << " to " << times.back() << " s)");
  return out;
}

}  // namespace

void line_metrics(const Run& run, const fs::path& file, json& summary) {
  const auto& lines = run.settings.lines;
  if (lines.empty()) return;
  const double h = run.geometry.smoothing_length;
  VSPH_CHECK(h > 0, "metrics.lines: no smoothing_length in the results or particles attributes");
  std::vector<std::string> head{"line",        "s_mm",          "x_mm",       "y_mm",
                                "z_mm",        "u_x [m/s]",     "u_y [m/s]",  "u_z [m/s]",
                                "u_std [m/s]", "pressure [Pa]", "p_std [Pa]", "kernel_sum [1]",
                                "steps"};
  std::string out = csv_line(head) + "\n";
  summary = json::array();
  for (const Line& line : lines) {
    const std::vector<Vec3> pts = line_points(line);
    const std::vector<size_t> steps = window_steps(run.data.times(), line);
    const size_t n = pts.size();
    // Per point: sums over the window's steps for the mean and the RMS fluctuation in time.
    std::vector<Vec3> u(n, Vec3::Zero());
    std::vector<double> uu(n, 0), p(n, 0), pp(n, 0), ks(n, 0);
    std::vector<size_t> hits(n, 0);
    for (size_t k : steps) {
      const LineValues v = interpolate(fluid_of(run.data, k), pts, h);
      for (size_t i = 0; i < n; ++i) {
        if (v.kernel_sum[i] <= 0) continue;
        ++hits[i];
        u[i] += v.velocity[i];
        uu[i] += v.velocity[i].squaredNorm();
        p[i] += v.pressure[i];
        pp[i] += v.pressure[i] * v.pressure[i];
        ks[i] += v.kernel_sum[i];
      }
    }
    size_t covered = 0;
    double s = 0;
    for (size_t i = 0; i < n; ++i) {
      if (i > 0) s += (pts[i] - pts[i - 1]).norm();
      std::vector<std::string> c{line.name, csv_number(1e3 * s), csv_number(1e3 * pts[i].x()),
                                 csv_number(1e3 * pts[i].y()), csv_number(1e3 * pts[i].z())};
      if (hits[i] == 0) {
        c.insert(c.end(), {"", "", "", "", "", "", "0", "0"});
      } else {
        ++covered;
        const double m = double(hits[i]);
        const Vec3 um = u[i] / m;
        const double pm = p[i] / m;
        c.insert(c.end(),
                 {csv_number(um.x()), csv_number(um.y()), csv_number(um.z()),
                  csv_number(std::sqrt(std::max(0.0, uu[i] / m - um.squaredNorm()))),
                  csv_number(pm), csv_number(std::sqrt(std::max(0.0, pp[i] / m - pm * pm))),
                  csv_number(ks[i] / m), std::to_string(hits[i])});
      }
      out += csv_line(c) + "\n";
    }
    VSPH_CHECK(covered > 0, "metrics.lines " << line.name << ": no point has fluid within 2h "
                                             << "(the line lies outside the lumen)");
    const double t0 = run.data.times()[steps.front()], t1 = run.data.times()[steps.back()];
    summary.push_back({{"name", line.name},
                       {"samples", n},
                       {"with_fluid", covered},
                       {"steps", steps.size()},
                       {"window_s", {t0, t1}}});
  }
  write_file_atomic(file, out);
}

}  // namespace vsph::metrics
