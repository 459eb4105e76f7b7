#include "valvesph/metrics/metrics_stage.hpp"

#include <cmath>
#include <fstream>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/h5.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/core/units.hpp"
#include "valvesph/metrics/time_series.hpp"

namespace vsph::metrics {

std::shared_ptr<Schema> metrics_schema() {
  auto plane = Schema::make("a cross-section plane (disc) through the lumen");
  plane->string("name", "", "name used in metric and curve names").required();
  plane->string("role", "flow",
                "flow: flow rate only; upstream/downstream: pressure drop ends; "
                "vena_contracta: jet velocity and continuity EOA",
                {"flow", "upstream", "downstream", "vena_contracta"});
  plane->numbers("centre", "mm", {}, {}, {}, "disc centre (patient frame)").required();
  plane->numbers("normal", "", {}, {}, {}, "disc normal; flow is positive along it").required();
  plane->number("radius", "mm", 0, 0.01, 1000, "disc radius").required();
  auto vplane = Schema::make("valve plane disc for the geometric orifice area");
  vplane->numbers("centre", "mm", {}, {}, {}, "disc centre").required();
  vplane->numbers("normal", "", {}, {}, {}, "disc normal (downstream)").required();
  vplane->number("radius", "mm", 0, 0.01, 1000, "disc radius (annulus)").required();

  auto line = Schema::make("a polyline through the lumen, sampled at evenly spaced points");
  line->string("name", "", "name (column line of lines.csv)").required();
  line->numbers("points", "mm", {}, {}, {},
                "vertices x, y, z, x, y, z, ... (patient frame, at least two)")
      .required();
  line->integer("samples", 101, 2, 100000,
                "sample points, evenly spaced in arc length, both ends included");
  line->numbers("window", "s", {}, 0.0, {},
                "[t0, t1]: average over the saved steps in it (steady flow); default: the last "
                "saved step")
      .optional();

  auto s = Schema::make("metrics stage: results -> metrics.json, curves.csv, fields.h5");
  s->number("cycle_start", "s", 0.0, 0.0, {},
            "start of the cardiac cycle the time-integrated "
            "metrics cover");
  s->number("cycle_period", "s", 0.8, 1e-3, 100.0,
            "length of the cardiac cycle; default: the solver's (solver.time.cycle_period) from "
            "its manifest, else 0.8 s")
      .optional();
  s->number("peak_systole_time", "s", 0.0, 0.0, {},
            "peak systole; default: the time of the "
            "largest step scalar transvalvular_pressure")
      .optional();
  s->number("contact_pressure_threshold", "kPa", 50.0, 0.0, {},
            "contact pressure counted as "
            "coaptation (Rim et al. 2014: 50 kPa)");
  s->number("coaptation_radius_mm", "mm", 1.0, 0.0, 20.0,
            "a free-edge particle is coapted when a "
            "contact particle lies this close");
  s->number("contact_distance", "mm", 0.0, 0.0, 20.0,
            "centre distance of two touching leaflets; "
            "default: the particles stage's contact_distance, else the spacing")
      .optional();
  s->number("footprint_factor", "", 0.71, 0.5, 2.0,
            "radius of a particle's projected footprint "
            "in spacings (0.71 closes a square lattice)");
  s->number("raster_cell_mm", "mm", 0.0, 1e-3, 10.0,
            "cell of the area raster; default: spacing / 4")
      .optional();
  s->number("closed_area_fraction", "", 0.05, 1e-4, 0.9,
            "valve counted closed below this share "
            "of the cycle's largest orifice area");
  s->number("leaflet_open_fraction", "", 0.05, 1e-3, 0.5,
            "mechanical leaflet: open above closed + this share of its stops' span "
            "(angle_open_deg - angle_closed_deg), closed below it; fully open above open - this "
            "share");
  s->number("neighbour_exclusion_mm", "mm", 0.0, 0.0, 100.0,
            "penetration check: particles of one leaflet closer than this in the reference "
            "(reference_position, else the first saved step) are neighbours, and leaflet particles "
            "this close to a chord's anchor belong "
            "to its insertion; default: 3 particle spacings (beyond the kernel support)")
      .optional();
  s->number("penetration_fraction", "", 0.5, 0.01, 1.0,
            "penetration check: a leaflet particle closer than this share of the contact "
            "distance to another leaflet, itself or a chord counts as inside it");
  s->number("slab_spacings", "", 2.0, 0.5, 20.0,
            "thickness of a plane's sampling slab in "
            "particle spacings");
  s->number("opening_offset_mm", "mm", 3.0, 0.0, 100.0,
            "openings are sampled this far inside the "
            "lumen");
  s->number("tawss_low", "Pa", 0.4, 0.0, {}, "low-TAWSS threshold");
  s->number("tawss_high", "Pa", 2.5, 0.0, {}, "high-TAWSS threshold");
  s->number("ecap_high", "", 1.38, 0.0, {}, "high-ECAP threshold in 1/Pa");
  s->number("gorlin_constant", "", 44.3, 1.0, 100.0,
            "Gorlin constant; default 44.3 for "
            "aortic_fsi, 37.7 for mitral_structural")
      .optional();
  s->numbers("valve_axis", "", {}, {}, {},
             "valve axis (atrium to ventricle, or ventricle to "
             "aorta); default: from results, particles or landmarks")
      .optional();
  s->section("valve_plane", vplane,
             "valve plane disc; default: the annulus-flagged leaflet "
             "particles")
      .optional();
  s->section_list("planes", plane,
                  "cross-section planes for flow, pressure drop and EOA; when given, no plane "
                  "is placed automatically");
  s->section_list("lines", line,
                  "lines along which the fluid velocity and pressure are interpolated (Shepard-"
                  "normalised SPH sum, Wendland C2, the particles' h) and averaged over a time "
                  "window: lines.csv");
  s->boolean("auto_planes", true,
             "aortic_fsi without metrics.planes: place lvot (upstream), vena_contracta and "
             "ascending (downstream) discs at the distances below along the segmentation's "
             "centreline (centreline.csv, with the segmentation folder as --in; normal its "
             "tangent, radius 1.1 x its section's farthest wall point), else along the inlet "
             "opening's straight axis (read from results, particles or landmarks; radius 1.1 x "
             "the inlet's)");
  s->number("lvot_distance_mm", "mm", 8.0, 0.0, 500.0,
            "auto plane lvot: arc length from the inlet along the centreline (else its axis)");
  s->number("vena_contracta_distance_mm", "mm", 20.0, 0.0, 500.0,
            "auto plane vena_contracta: arc length from the inlet along the centreline");
  s->number("ascending_distance_mm", "mm", 35.0, 0.0, 500.0,
            "auto plane ascending: arc length from the inlet along the centreline (defaults: "
            "the aortic_arch example's planes, placed along its inlet axis by hand)");
  // keys in mm carry _mm (issue 25): the old names say where they went
  s->moved("coaptation_radius", "metrics.coaptation_radius_mm");
  s->moved("raster_cell", "metrics.raster_cell_mm");
  s->moved("neighbour_exclusion", "metrics.neighbour_exclusion_mm");
  s->moved("opening_offset", "metrics.opening_offset_mm");
  s->moved("lvot_distance", "metrics.lvot_distance_mm");
  s->moved("vena_contracta_distance", "metrics.vena_contracta_distance_mm");
  s->moved("ascending_distance", "metrics.ascending_distance_mm");
  return s;
}

namespace {

Vec3 vec3_of(const std::vector<double>& v, const std::string& what) {
  VSPH_CHECK(v.size() == 3, what << ": expected 3 numbers, got " << v.size());
  return Vec3(v[0], v[1], v[2]);
}

Vec3 unit_of(const std::vector<double>& v, const std::string& what) {
  Vec3 n = vec3_of(v, what);
  VSPH_CHECK(n.norm() > 0, what << ": zero vector");
  return n.normalized();
}

}  // namespace

Settings Settings::from(const Config& c, const std::string& scenario) {
  Settings s;
  s.cycle_start = c.si("cycle_start");
  if (c.has("cycle_period")) s.cycle_period = c.si("cycle_period");
  if (c.has("peak_systole_time")) s.peak_systole_time = c.si("peak_systole_time");
  s.contact_threshold = c.si("contact_pressure_threshold");
  s.coaptation_radius = c.si("coaptation_radius_mm");
  if (c.has("contact_distance")) s.contact_distance = c.si("contact_distance");
  s.footprint_factor = c.number("footprint_factor");
  if (c.has("raster_cell_mm")) s.raster_cell = c.si("raster_cell_mm");
  s.closed_fraction = c.number("closed_area_fraction");
  s.leaflet_open_fraction = c.number("leaflet_open_fraction");
  s.slab_factor = c.number("slab_spacings");
  if (c.has("neighbour_exclusion_mm")) s.neighbour_exclusion = c.si("neighbour_exclusion_mm");
  s.penetration_fraction = c.number("penetration_fraction");
  s.opening_offset = c.si("opening_offset_mm");
  s.tawss_low = c.si("tawss_low");
  s.tawss_high = c.si("tawss_high");
  s.ecap_high = c.number("ecap_high");
  // Gorlin & Gorlin 1951: 44.3 for the aortic valve, 37.7 (44.3 x 0.85) for the mitral valve.
  s.gorlin_constant = c.has("gorlin_constant")          ? c.number("gorlin_constant")
                      : scenario == "mitral_structural" ? 37.7
                                                        : 44.3;
  const std::string p = c.path();
  if (c.has("valve_axis")) s.valve_axis = unit_of(c.numbers("valve_axis"), p + ".valve_axis");
  if (c.has("valve_plane")) {
    Config v = c.section("valve_plane");
    Plane pl;
    pl.name = "valve_plane";
    pl.centre = vec3_of(v.numbers_si("centre"), v.path() + ".centre");
    pl.normal = unit_of(v.numbers("normal"), v.path() + ".normal");
    pl.radius = v.si("radius");
    s.valve_plane = pl;
  }
  for (const Config& q : c.sections("planes")) {
    Plane pl;
    pl.name = q.string("name");
    pl.centre = vec3_of(q.numbers_si("centre"), q.path() + ".centre");
    pl.normal = unit_of(q.numbers("normal"), q.path() + ".normal");
    pl.radius = q.si("radius");
    for (const Plane& o : s.planes)
      VSPH_CHECK(o.name != pl.name, q.path() << ".name: plane " << pl.name << " declared twice");
    s.planes.push_back(pl);
    s.plane_roles.push_back(q.string("role"));
  }
  for (const Config& q : c.sections("lines")) {
    Line l;
    l.name = q.string("name");
    const std::vector<double> v = q.numbers_si("points");
    VSPH_CHECK(v.size() >= 6 && v.size() % 3 == 0,
               q.path() << ".points: needs x, y, z of at least two points, got " << v.size()
                        << " numbers");
    for (size_t i = 0; i < v.size(); i += 3) l.vertices.emplace_back(v[i], v[i + 1], v[i + 2]);
    l.samples = q.integer("samples");
    if (q.has("window")) {
      const std::vector<double> w = q.numbers_si("window");
      VSPH_CHECK(w.size() == 2 && w[0] <= w[1], q.path()
                                                    << ".window: needs [t0, t1] with t0 <= t1");
      l.window = std::make_pair(w[0], w[1]);
    }
    for (const Line& o : s.lines)
      VSPH_CHECK(o.name != l.name, q.path() << ".name: line " << l.name << " declared twice");
    s.lines.push_back(l);
  }
  s.auto_planes = c.boolean("auto_planes");
  s.auto_plane_distances = {c.si("lvot_distance_mm"), c.si("vena_contracta_distance_mm"),
                            c.si("ascending_distance_mm")};
  VSPH_CHECK(
      s.auto_plane_distances[0] < s.auto_plane_distances[1] &&
          s.auto_plane_distances[1] < s.auto_plane_distances[2],
      p << ": lvot_distance_mm < vena_contracta_distance_mm < ascending_distance_mm expected, got "
        << c.number("lvot_distance_mm") << ", " << c.number("vena_contracta_distance_mm") << ", "
        << c.number("ascending_distance_mm") << " mm");
  return s;
}

namespace {

std::optional<Vec3> json_vec3(const json& j, const char* key, double scale) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_array() || j[key].size() != 3)
    return std::nullopt;
  return Vec3(j[key][0].get<double>(), j[key][1].get<double>(), j[key][2].get<double>()) * scale;
}

// Openings as {name, kind, centre m, normal, radius m}; `mm` for landmarks.json.
json normalised_openings(const json& list, bool mm) {
  json out = json::array();
  if (!list.is_array()) return out;
  const double L = mm ? 1e-3 : 1.0;
  for (const json& o : list) {
    auto c = json_vec3(o, "centre", L);
    auto n = json_vec3(o, "normal", 1.0);
    if (!c || !n || !o.contains("name")) continue;
    double r = 0;
    if (o.contains("radius"))
      r = o["radius"].get<double>() * L;
    else if (o.contains("diameter"))
      r = 0.5 * o["diameter"].get<double>() * L;
    else if (o.contains("diameter_mm"))
      r = 0.5e-3 * o["diameter_mm"].get<double>();
    else if (o.contains("area"))
      r = std::sqrt(o["area"].get<double>() * L * L / M_PI);
    else if (o.contains("area_mm2"))
      r = std::sqrt(o["area_mm2"].get<double>() * 1e-6 / M_PI);
    if (r <= 0) continue;
    out.push_back({{"name", o["name"]},
                   {"kind", o.value("kind", "outlet")},
                   {"centre", {c->x(), c->y(), c->z()}},
                   {"normal", {n->normalized().x(), n->normalized().y(), n->normalized().z()}},
                   {"radius", r}});
  }
  return out;
}

void take(Geometry& g, const json& a, bool mm) {
  if (!a.is_object()) return;
  if (g.spacing <= 0 && a.contains("spacing") && a["spacing"].is_number())
    g.spacing = a["spacing"].get<double>() * (mm ? 1e-3 : 1.0);
  if (g.smoothing_length <= 0 && a.contains("smoothing_length") &&
      a["smoothing_length"].is_number())
    g.smoothing_length = a["smoothing_length"].get<double>() * (mm ? 1e-3 : 1.0);
  if (g.contact_distance <= 0 && a.contains("contact_distance") &&
      a["contact_distance"].is_number())
    g.contact_distance = a["contact_distance"].get<double>() * (mm ? 1e-3 : 1.0);
  if (!g.valve_axis)
    if (auto v = json_vec3(a, "valve_axis", 1.0); v && v->norm() > 0)
      g.valve_axis = v->normalized();
  if (!g.annulus_centre) g.annulus_centre = json_vec3(a, "annulus_centre", mm ? 1e-3 : 1.0);
  if (g.openings.empty() && a.contains("openings"))
    g.openings = normalised_openings(a["openings"], mm);
}

}  // namespace

Geometry load_geometry(const ResultsData& data, const std::vector<fs::path>& in_dirs) {
  Geometry g;
  take(g, data.attributes(), false);
  // The mechanical valve's own plane: housing centre, axis and diameter (particles-stage
  // attributes of its body).
  if (data.has_body("mechanical_valve")) {
    const json& a = g.mechanical_valve =
        data.step(0, {"position"}).body("mechanical_valve").attributes;
    auto c = json_vec3(a, "centre", 1.0);
    auto n = json_vec3(a, "axis", 1.0);
    if (c && n && n->norm() > 0 && a.contains("diameter") && a["diameter"].is_number()) {
      Plane h;
      h.name = "mechanical_valve";
      h.centre = *c;
      h.normal = n->normalized();
      h.radius = 0.5 * a["diameter"].get<double>();
      g.housing = h;
    }
  }
  for (const fs::path& d : in_dirs) {
    auto m = Manifest::read(d);
    if (!m) continue;
    if (m->stage == "particles" && fs::exists(d / "particles.h5")) {
      h5::Handle f = h5::open_file(d / "particles.h5");
      take(g, read_set_attributes(f.id(), (d / "particles.h5").string()), false);
    } else if (m->stage == "segmentation" && fs::exists(d / "landmarks.json")) {
      const std::string f = (d / "landmarks.json").string();
      const json j = read_json_file(f);
      take(g, j, true);
      if (j.is_object() && j.contains("centreline")) {
        const json& c = j["centreline"];
        VSPH_CHECK(c.is_object() && c.contains("file") && c["file"].is_string() &&
                       fs::path(c["file"].get<std::string>()).filename().string() ==
                           c["file"].get<std::string>() &&
                       c.contains("from") && c["from"].is_string(),
                   f << ": centreline: expected {\"file\": a file name in its folder, \"from\": "
                        "an opening name}, got "
                     << c.dump());
        g.centreline_file = (d / c["file"].get<std::string>()).string();
        g.centreline_from = c["from"].get<std::string>();
        g.centreline = read_centreline_csv(g.centreline_file);
      }
    }
  }
  return g;
}

std::pair<double, double> Run::require_cycle() const {
  VSPH_CHECK(cycle, cycle_error);
  return *cycle;
}

std::pair<double, double> Run::search_window() const {
  if (cycle) return *cycle;
  return {data.times().front(), data.times().back()};
}

namespace {

// The cycle length the solver was given (one declaration: the metrics do not ask again), from
// its manifest's resolved configuration; the pointer names it for the summary.
std::optional<std::pair<double, std::string>> solver_cycle(const std::vector<fs::path>& in_dirs) {
  const std::string key = "/solver/time/cycle_period";
  for (const fs::path& d : in_dirs) {
    auto m = Manifest::read(d);
    if (!m || m->stage != "solver") continue;
    const json::json_pointer ptr(key);
    if (m->config.contains(ptr) && m->config.at(ptr).is_number())
      return std::make_pair(m->config.at(ptr).get<double>(), key.substr(1));
  }
  return std::nullopt;
}

fs::path results_file(const std::vector<fs::path>& in_dirs) {
  for (const fs::path& d : in_dirs) {
    auto m = Manifest::read(d);
    if (m && m->stage == "solver") {
      VSPH_CHECK(fs::exists(d / "results.h5"), (d / "results.h5").string() << ": missing");
      return d / "results.h5";
    }
  }
  VSPH_FAIL("--in: none of the folders is a solver stage folder (manifest stage \"solver\")");
}

}  // namespace

void run_metrics(StageContext& ctx) {
  ResultsData data(results_file(ctx.in_dirs));
  const std::string scenario = ctx.kase.scenario;
  Settings settings = Settings::from(ctx.section("metrics"), scenario);
  std::string cycle_source = "metrics.cycle_period";
  if (!ctx.section("metrics").has("cycle_period")) {
    const auto solver = solver_cycle(ctx.in_dirs);
    settings.cycle_period = solver ? solver->first : 0.8;
    cycle_source = solver ? solver->second : "default 0.8 s (no solver cycle in its manifest)";
  }
  ctx.summary["cycle"] = {{"start_s", settings.cycle_start},
                          {"period_s", settings.cycle_period},
                          {"period_source", cycle_source}};
  Geometry geometry = load_geometry(data, ctx.in_dirs);
  if (settings.valve_axis) geometry.valve_axis = settings.valve_axis;
  std::string plane_source = "metrics.planes";
  if (settings.planes.empty() && settings.auto_planes && scenario == "aortic_fsi")
    plane_source = place_auto_planes(settings, geometry);
  json planes = json::array();
  for (size_t i = 0; i < settings.planes.size(); ++i) {
    const Plane& p = settings.planes[i];
    planes.push_back({{"name", p.name},
                      {"role", settings.plane_roles[i]},
                      {"centre_mm", {1e3 * p.centre.x(), 1e3 * p.centre.y(), 1e3 * p.centre.z()}},
                      {"normal", {p.normal.x(), p.normal.y(), p.normal.z()}},
                      {"radius_mm", 1e3 * p.radius}});
  }
  ctx.summary["planes"] = {{"source", plane_source}, {"planes", planes}};
  MetricSheet sheet;
  Curves curves(data.times());
  ParticleSet fields;
  Run run{data, settings, geometry, scenario, sheet, curves, fields, {}, {}, {}, {}};
  const double t0 = settings.cycle_start, t1 = settings.cycle_start + settings.cycle_period;
  try {
    window_nodes(data.times(), t0, t1);
    run.cycle = std::make_pair(t0, t1);
  } catch (const Error& e) {
    run.cycle_error = e.what();
  }
  log::info() << "metrics: " << data.steps() << " steps of " << data.file().string()
              << (run.cycle ? "" : " (" + run.cycle_error + ")");

  peak_systole_metrics(run);
  orifice_metrics(run);
  if (scenario == "mitral_structural" || data.has_body("leaflets")) leaflet_stress_metrics(run);
  if (scenario == "mitral_structural") {
    coaptation_metrics(run);
    separation_metrics(run);
  }
  if (scenario == "aortic_fsi") {
    flow_metrics(run);
    valve_cycle_metrics(run);
    wall_shear_metrics(run);
  }
  VSPH_CHECK(sheet.ok_count() > 0, "metrics: no metric could be computed from "
                                       << data.file().string() << " (" << sheet.all().front().reason
                                       << ")");
  write_file_atomic(ctx.out / "metrics.json", sheet.to_json(ctx.kase.id, scenario).dump(1) + "\n");
  curves.write(ctx.out / "curves.csv");
  if (!settings.lines.empty()) line_metrics(run, ctx.out / "lines.csv", ctx.summary["lines"]);
  if (!fields.bodies.empty()) {
    write_particles_file(ctx.out / "fields.h5", fields);
    write_xdmf(ctx.out / "fields.xdmf", "fields.h5", {{0.0, "/", &fields}}, false);
  }
  ctx.summary["metrics_ok"] = sheet.ok_count();
  ctx.summary["metrics_not_computed"] = sheet.missing_count();
  ctx.summary["steps"] = data.steps();
  log::info() << "metrics: " << sheet.ok_count() << " computed, " << sheet.missing_count()
              << " not computed";
}

StageSpec metrics_stage_spec() {
  StageSpec s;
  s.stage = "metrics";
  s.tool = "valvesph-metrics";
  s.purpose = "solver results -> metrics.json (values with units), curves.csv, fields.h5/.xdmf";
  s.scenarios = {"mitral_structural", "aortic_fsi"};
  s.sections = {{"metrics", metrics_schema()}};
  s.min_in = 1;
  s.max_in = 3;
  s.run = run_metrics;
  return s;
}

}  // namespace vsph::metrics
