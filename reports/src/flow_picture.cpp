// The jet: fluid velocity magnitude in a thin slab about the valve's mid-plane (the metrics
// stage's valve_plane, else its vena_contracta plane) at the metrics stage's peak systole,
// seen along the flow.
#include <algorithm>
#include <cmath>

#include "report_sections.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/reports/html.hpp"

namespace vsph::reports {

namespace {

struct Disc {
  std::string name;
  std::array<double, 3> centre, normal;  // mm, unit
  double radius = 0;                     // mm
};

std::optional<Disc> disc_of(const json& j, const std::string& name) {
  auto v3 = [](const json& a) {
    return a.is_array() && a.size() == 3 && a[0].is_number() && a[1].is_number() &&
           a[2].is_number();
  };
  if (!j.is_object() || !v3(j.value("centre", json())) || !v3(j.value("normal", json())) ||
      !j.value("radius", json()).is_number())
    return std::nullopt;
  Disc d{name,
         {j["centre"][0], j["centre"][1], j["centre"][2]},
         {j["normal"][0], j["normal"][1], j["normal"][2]},
         j["radius"].get<double>()};
  const double n =
      std::sqrt(d.normal[0] * d.normal[0] + d.normal[1] * d.normal[1] + d.normal[2] * d.normal[2]);
  if (!(n > 0)) return std::nullopt;
  for (double& x : d.normal) x /= n;
  return d;
}

// The valve plane, else the vena contracta plane, of the metrics stage's resolved config.
std::optional<Disc> mid_plane(const ReportBuild& b) {
  const json& cfg = b.main.folders.at("metrics").manifest.config;
  const json m = cfg.value("metrics", json::object());
  if (auto d = disc_of(m.value("valve_plane", json()), "valve plane")) return d;
  for (const auto& p : m.value("planes", json::array()))
    if (p.is_object() && p.value("role", "") == "vena_contracta")
      if (auto d = disc_of(p, "plane " + p.value("name", std::string("vena_contracta")))) return d;
  return std::nullopt;
}

}  // namespace

std::optional<PictureSpec> jet_picture(const ReportBuild& b, std::string& why) {
  const StageFolder* solver = b.main.stage("solver");
  if (!solver || !fs::exists(solver->dir / "results.h5"))
    return why = "no solver folder with results.h5 given to the report", std::nullopt;
  const Metric* peak = b.main.metrics.find("peak_systole_time");
  if (!peak || !peak->is_number())
    return why = "the metrics stage did not compute peak_systole_time", std::nullopt;
  auto plane = mid_plane(b);
  if (!plane)
    return why = "the metrics stage has no valve_plane and no vena_contracta plane", std::nullopt;
  const double t = peak->value.get<double>();
  ResultsReader r(solver->dir / "results.h5");
  ParticleSet s = r.step(output_step_at(solver->dir / "results.h5", t), {"position", "velocity"});
  if (!s.has("fluid") || !s.body("fluid").has("velocity"))
    return why = "results.h5 has no fluid velocity at peak systole", std::nullopt;
  const Body& f = s.body("fluid");
  const double spacing_mm = b.ctx.spacing_mm;
  PictureSpec p;
  const auto& x = f.at("position").real;
  const auto& v = f.at("velocity").real;
  const auto& c = plane->centre;
  const auto& n = plane->normal;
  for (size_t i = 0; i < f.count; ++i) {
    double d[3], along = 0, r2 = 0;
    for (int k = 0; k < 3; ++k) d[k] = x[3 * i + k] * 1e3 - c[k], along += d[k] * n[k];
    for (int k = 0; k < 3; ++k) r2 += std::pow(d[k] - along * n[k], 2);
    // A slab one spacing thick (half on each side) within the plane's disc.
    if (std::fabs(along) > 0.5 * spacing_mm || r2 > plane->radius * plane->radius) continue;
    for (int k = 0; k < 3; ++k) p.points_mm.push_back(x[3 * i + k] * 1e3);
    p.scalars.push_back(
        std::sqrt(v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2]));
  }
  if (p.scalars.size() < 3)
    return why = "fewer than 3 fluid particles within half a spacing of the " + plane->name,
           std::nullopt;
  // Drawn as the plane's triangulation of those particles, the speed interpolated between.
  SheetPart sheet;
  const std::array<double, 3> e1 =
      std::fabs(n[0]) < 0.9 ? std::array<double, 3>{1, 0, 0} : std::array<double, 3>{0, 1, 0};
  std::array<double, 3> u{e1[0] - n[0] * (e1[0] * n[0] + e1[1] * n[1] + e1[2] * n[2]),
                          e1[1] - n[1] * (e1[0] * n[0] + e1[1] * n[1] + e1[2] * n[2]),
                          e1[2] - n[2] * (e1[0] * n[0] + e1[1] * n[1] + e1[2] * n[2])};
  const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& x : u) x /= un;
  const std::array<double, 3> w{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
                                n[0] * u[1] - n[1] * u[0]};
  for (size_t i = 0; i < p.scalars.size(); ++i) {
    double a = 0, bb = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = p.points_mm[3 * i + k] - c[k];
      a += d * u[k], bb += d * w[k];
      sheet.points_mm.push_back(p.points_mm[3 * i + k]);
    }
    sheet.chart.push_back(a), sheet.chart.push_back(bb);
    sheet.value.push_back(p.scalars[i]);
    sheet.column.push_back(i);
  }
  sheet.reference_mm = sheet.points_mm;
  // Triangles longer than 2.5 particle distances span a gap (the median nearest neighbour in
  // the plane: the fluid's spacing where it is not the particles stage's).
  std::vector<double> nearest(p.scalars.size(), INFINITY);
  for (size_t i = 0; i < nearest.size(); ++i)
    for (size_t j = 0; j < nearest.size(); ++j)
      if (i != j)
        nearest[i] =
            std::min(nearest[i], std::hypot(sheet.chart[2 * i] - sheet.chart[2 * j],
                                            sheet.chart[2 * i + 1] - sheet.chart[2 * j + 1]));
  p.sheets = {sheet};
  p.max_edge_mm = 2.5 * std::max(spacing_mm, quantile(nearest, 0.5));
  const ColourRange cr = robust_range(p.scalars, "m/s");
  p.name = "flow_velocity_plane";
  p.title = "Velocity magnitude on the " + plane->name + ", " +
            (b.ctx.whole_cycle ? "peak systole" : "the window's peak");
  p.caption = p.title + " (t = " + format_number(t) + " s): the " +
              std::to_string(p.scalars.size()) + " fluid particles within " +
              format_number(0.5 * spacing_mm) +
              " mm of the plane, triangulated in it, the speed interpolated between them; seen "
              "along the flow. " +
              cr.caption + ".";
  p.scalar_title = "|v| [m/s]";
  p.range = {cr.lo, cr.hi};
  // Camera upstream looking along the flow; superior (LPS +z) up, else anterior.
  p.direction = {-n[0], -n[1], -n[2]};
  p.up = std::fabs(n[2]) < 0.9 ? std::array<double, 3>{0, 0, 1} : std::array<double, 3>{0, -1, 0};
  return p;
}

}  // namespace vsph::reports
