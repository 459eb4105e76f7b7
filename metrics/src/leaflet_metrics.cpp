// Peak systole, orifice area over time, leaflet stresses and coaptation / prolapse.
#include <cmath>
#include <map>

#include "valvesph/core/check.hpp"
#include "valvesph/core/stress.hpp"
#include "valvesph/core/units.hpp"
#include "valvesph/metrics/coaptation.hpp"
#include "valvesph/metrics/metrics_stage.hpp"
#include "valvesph/metrics/orifice.hpp"
#include "valvesph/metrics/statistics.hpp"
#include "valvesph/metrics/time_series.hpp"

namespace vsph::metrics {

namespace {

Metric at(Metric m, json value, double t) {
  m.value = std::move(value);
  m.time = t;
  return m;
}

double require_spacing(const Run& run, const std::string& what) {
  VSPH_CHECK(run.geometry.spacing > 0,
             "no particle spacing in the results, particles.h5 or "
             "landmarks (needed for "
                 << what << ")");
  return run.geometry.spacing;
}

size_t require_peak(const Run& run) {
  VSPH_CHECK(run.peak_step, "peak systole is unknown (see peak_systole_time)");
  return *run.peak_step;
}

// The valve orifice at one step: raster of the annulus ring (or declared valve plane) and
// the particles that can cover it.
struct Orifice {
  PlaneFrame frame;
  std::optional<PlaneRaster> raster;
  std::vector<Vec3> obstacles;
  std::vector<Vec3> ring;
};

Orifice orifice_at(const Run& run, size_t k, double spacing) {
  const Settings& s = run.settings;
  const double cell = s.raster_cell.value_or(spacing / 4.0);
  Orifice o;
  if (run.data.has_body("leaflets")) {
    ParticleSet set = run.data.step(k, {"position", "flags"});
    const Body& b = set.body("leaflets");
    std::vector<Vec3> x = vec3s(b.at("position"));
    std::vector<int> flags = ints_or_zero(b, "flags");
    for (size_t i = 0; i < x.size(); ++i) {
      o.obstacles.push_back(x[i]);
      if (flags[i] & kFlagAnnulus) o.ring.push_back(x[i]);
    }
  }
  if (run.data.has_body("mechanical_valve")) {
    ParticleSet set = run.data.step(k, {"position"});
    const Body& mv = set.body("mechanical_valve");
    for (const Vec3& p : vec3s(mv.at("position"))) o.obstacles.push_back(p);
  }
  VSPH_CHECK(!o.obstacles.empty(), "results have no leaflets or mechanical_valve body");
  if (auto vp = run.geometry.valve_plane(s)) {
    o.frame = PlaneFrame::make(vp->centre, vp->normal);
    o.raster.emplace(PlaneRaster::disc(o.frame, vp->radius, cell));
  } else {
    VSPH_CHECK(o.ring.size() >= 3,
               "no annulus-flagged leaflet particles, no mechanical valve "
               "housing and no metrics.valve_plane declared");
    Vec3 orient = run.geometry.valve_axis.value_or(Vec3::UnitZ());
    o.frame = fit_plane(o.ring, orient);
    o.raster.emplace(o.frame, ordered_ring(o.frame, o.ring), cell);
  }
  return o;
}

}  // namespace

void peak_systole_metrics(Run& run) {
  auto m_t = declare("peak_systole_time", "timing", "s",
                     "time of the largest transvalvular pressure in the cycle (step scalars)");
  auto m_p = declare("peak_transvalvular_pressure", "timing", "mmHg",
                     "largest transvalvular pressure in the cycle (step scalars)");
  const auto& times = run.data.times();
  if (run.data.has_scalar("transvalvular_pressure")) {
    std::vector<double> p = run.data.scalar_series("transvalvular_pressure");
    for (size_t k = 0; k < p.size(); ++k)
      run.curves.set("transvalvular_pressure", "mmHg", k, p[k] / units::kMmHg);
  }
  if (run.settings.peak_systole_time) {
    size_t k = nearest_index(times, *run.settings.peak_systole_time);
    run.peak_step = k;
    m_t.definition = "declared in the case (metrics.peak_systole_time), nearest saved time";
    run.sheet.add(at(m_t, times[k], times[k]));
    if (!run.data.has_scalar("transvalvular_pressure")) return;
    m_p.definition = "transvalvular pressure at the declared peak systole (step scalars)";
    run.sheet.add(
        at(m_p, run.data.scalar_series("transvalvular_pressure")[k] / units::kMmHg, times[k]));
    return;
  }
  // Without a transvalvular pressure, an aortic case takes the peak of the inlet flow.
  std::string inlet_flow;
  for (const json& o : run.geometry.openings)
    if (o["kind"] == "inlet" && run.data.has_scalar("flow_" + o["name"].get<std::string>()))
      inlet_flow = "flow_" + o["name"].get<std::string>();
  if (run.scenario == "aortic_fsi" && !run.data.has_scalar("transvalvular_pressure") &&
      !inlet_flow.empty()) {
    auto m_q = declare("peak_systole_time", "timing", "s",
                       "time of the largest inlet flow (step scalar " + inlet_flow +
                           ") in the cycle; the results have no transvalvular_pressure");
    run.sheet.attempt({m_q}, [&] {
      std::vector<double> q = run.data.scalar_series(inlet_flow);
      auto [a, b] = run.search_window();
      size_t best = times.size();
      for (size_t k = 0; k < times.size(); ++k)
        if (times[k] >= a && times[k] <= b && (best == times.size() || q[k] > q[best])) best = k;
      VSPH_CHECK(best < times.size(), "no saved step inside the cycle");
      run.peak_step = best;
      return std::vector<Metric>{at(m_q, times[best], times[best])};
    });
    return;
  }
  run.sheet.attempt({m_t, m_p}, [&] {
    std::vector<double> p = run.data.scalar_series("transvalvular_pressure");
    auto [a, b] = run.search_window();
    size_t best = times.size();
    for (size_t k = 0; k < times.size(); ++k)
      if (times[k] >= a && times[k] <= b && (best == times.size() || p[k] > p[best])) best = k;
    VSPH_CHECK(best < times.size(), "no saved step inside the cycle");
    run.peak_step = best;
    return std::vector<Metric>{at(m_t, times[best], times[best]),
                               at(m_p, p[best] / units::kMmHg, times[best])};
  });
}

void orifice_metrics(Run& run) {
  const bool mitral = run.scenario == "mitral_structural";
  const std::string cycle_def =
      " the orifice area (annulus interior not covered by the "
      "projected leaflets)";
  auto m_max = declare("orifice_area_max", "timing", "mm^2",
                       "largest geometric orifice area (annulus interior not covered by the "
                       "projected leaflets) in the cycle");
  auto m_open = declare("valve_opening_time", "timing", "1", "");
  auto m_close = declare("valve_closing_time", "timing", "1", "");
  const std::string pct =
      std::to_string(static_cast<int>(std::round(100 * run.settings.closed_fraction)));
  m_open.definition = "first time, as a fraction of the cycle, that" + cycle_def + " rises above " +
                      pct + " % of its cycle maximum";
  m_close.definition = "first time, as a fraction of the cycle, that" + cycle_def +
                       " falls below " + pct + " % of its cycle maximum";
  auto m_peak = mitral ? declare("regurgitant_orifice_area", "coaptation", "mm^2",
                                 "annulus interior not covered by the leaflets projected on the "
                                 "annulus plane at peak systole")
                       : declare("geometric_orifice_area", "orifice", "cm^2",
                                 "valve-plane orifice not covered by the projected leaflets at "
                                 "peak systole");
  std::vector<double> area(run.data.steps(), std::nan(""));
  std::string area_error;
  try {
    double spacing = require_spacing(run, "the orifice area");
    double r = run.settings.footprint_factor * spacing;
    for (size_t k = 0; k < run.data.steps(); ++k) {
      Orifice o = orifice_at(run, k, spacing);
      area[k] = o.raster->open_area(o.obstacles, r);
      run.curves.set("orifice_area", "mm^2", k, area[k] * 1e6);
    }
  } catch (const Error& e) {
    area_error = e.what();
  }
  if (!area_error.empty()) {
    run.sheet.fail({m_max, m_open, m_close, m_peak}, area_error);
    return;
  }
  run.sheet.attempt({m_peak}, [&] {
    size_t k = require_peak(run);
    double v = mitral ? area[k] * 1e6 : area[k] * 1e4;
    return std::vector<Metric>{at(m_peak, v, run.data.times()[k])};
  });
  run.sheet.attempt({m_max, m_open, m_close}, [&] {
    auto [t0, t1] = run.require_cycle();
    std::vector<Node> nodes = window_nodes(run.data.times(), t0, t1);
    std::vector<double> t = node_times(nodes), a = at_nodes(nodes, area);
    size_t kmax = argmax(a);
    VSPH_CHECK(a[kmax] > 0, "the orifice is closed during the whole cycle");
    std::vector<Metric> out{at(m_max, a[kmax] * 1e6, t[kmax])};
    double level = run.settings.closed_fraction * a[kmax];
    for (bool rising : {true, false}) {
      Metric m = rising ? m_open : m_close;
      m.window = std::make_pair(t0, t1);
      if (auto tc = first_crossing(t, a, level, rising)) {
        m.value = (*tc - t0) / (t1 - t0);
        out.push_back(m);
      } else {
        m.status = "not_computed";
        m.reason = m.name + ": the orifice area never " +
                   (rising ? "rises above " : "falls below ") + pct +
                   " % of its maximum in the cycle";
        out.push_back(m);
      }
    }
    return out;
  });
}

namespace {

// Per-particle maximum principal and von Mises Cauchy stress; with both the solver's sigma
// and F, P, sigma is used and the largest relative difference to P F^T / J is returned.
double particle_stresses(const Body& b, bool has_sigma, bool has_fp, std::vector<double>& s1,
                         std::vector<double>& svm) {
  s1.assign(b.count, 0.0);
  svm.assign(b.count, 0.0);
  double check = 0.0;
  for (size_t i = 0; i < b.count; ++i) {
    Mat3 sigma;
    if (has_fp) {
      Mat3 F = mat3_row_major(&b.at("deformation_gradient").real[9 * i]);
      Mat3 P = mat3_row_major(&b.at("first_piola").real[9 * i]);
      sigma = cauchy_stress(F, P);
      if (has_sigma) {
        Mat3 stored = mat3_row_major(&b.at("cauchy_stress").real[9 * i]);
        double scale = std::max(stored.norm(), sigma.norm());
        if (scale > 0) check = std::max(check, (stored - sigma).norm() / scale);
        sigma = stored;
      }
    } else {
      sigma = mat3_row_major(&b.at("cauchy_stress").real[9 * i]);
    }
    s1[i] = max_principal_stress(sigma);
    svm[i] = von_mises(sigma);
  }
  return check;
}

std::string scope_name(const Run& run, int leaflet) {
  if (run.scenario == "mitral_structural") return leaflet == 0 ? "anterior" : "posterior";
  return "cusp" + std::to_string(leaflet + 1);
}

}  // namespace

void leaflet_stress_metrics(Run& run) {
  const std::vector<std::string> quantities{"max_principal_stress", "von_mises_stress"};
  std::vector<Metric> expected;
  for (const auto& q : quantities)
    for (const char* st : {"mean", "median", "p95", "max"})
      expected.push_back(declare(
          q + "_" + st + "_all", "leaflet_stress", "kPa",
          std::string(st) + " over all leaflet particles of the " + q + " at peak systole"));
  run.sheet.attempt(expected, [&] {
    size_t k = require_peak(run);
    const double t = run.data.times()[k];
    const bool has_sigma = run.data.has_field("leaflets", "cauchy_stress");
    const bool has_fp = run.data.has_field("leaflets", "deformation_gradient") &&
                        run.data.has_field("leaflets", "first_piola");
    if (!has_sigma)
      run.data.require("leaflets", {"deformation_gradient", "first_piola"}, "leaflet stress");
    ParticleSet set = run.data.step(k);
    const Body& b = set.body("leaflets");
    std::vector<double> s1, svm;
    double check = particle_stresses(b, has_sigma, has_fp, s1, svm);
    // Curves over the cycle: mean and largest maximum principal stress per saved step.
    for (size_t j = 0; j < run.data.steps(); ++j) {
      ParticleSet sj = run.data.step(j, {"deformation_gradient", "first_piola", "cauchy_stress"});
      std::vector<double> a, v;
      particle_stresses(sj.body("leaflets"), has_sigma, has_fp, a, v);
      if (a.empty()) continue;
      Summary su = summarize(a);
      run.curves.set("max_principal_stress_mean", "kPa", j, su.mean / 1e3);
      run.curves.set("max_principal_stress_max", "kPa", j, su.max / 1e3);
    }
    std::vector<int> lid = ints_or_zero(b, "leaflet_id"), region = ints_or_zero(b, "region");
    std::vector<Vec3> x = vec3s(b.at("position"));
    // Scopes: all, each leaflet, each region present.
    std::vector<std::pair<std::string, std::vector<size_t>>> scopes{{"all", {}}};
    std::map<int, std::vector<size_t>> by_leaflet, by_region;
    for (size_t i = 0; i < b.count; ++i) {
      scopes[0].second.push_back(i);
      by_leaflet[lid[i]].push_back(i);
      if (region[i] != kRegionNone) by_region[region[i]].push_back(i);
    }
    for (auto& [l, idx] : by_leaflet) scopes.emplace_back(scope_name(run, l), idx);
    for (auto& [r, idx] : by_region) scopes.emplace_back(region_name(r), idx);
    std::vector<Metric> out;
    for (size_t qi = 0; qi < 2; ++qi) {
      const std::vector<double>& v = qi == 0 ? s1 : svm;
      const std::string& q = quantities[qi];
      const std::string label = qi == 0 ? "maximum principal Cauchy stress (sigma = P F^T / J)"
                                        : "von Mises Cauchy stress";
      for (const auto& [scope, idx] : scopes) {
        std::vector<double> sv;
        for (size_t i : idx) sv.push_back(v[i]);
        Summary su = summarize(sv);
        std::string who = scope == "all" ? "all leaflet particles" : "particles of " + scope;
        const std::pair<const char*, double> st[] = {
            {"mean", su.mean}, {"median", su.median}, {"p95", su.p95}, {"max", su.max}};
        for (const auto& [sn, val] : st)
          out.push_back(at(
              declare(q + "_" + sn + "_" + scope, "leaflet_stress", "kPa",
                      std::string(sn) + " over " + who + " of the " + label + " at peak systole"),
              val / 1e3, t));
        if (scope == "all") {
          size_t imax = idx[su.argmax];
          Metric loc =
              at(declare(q + "_max_location", "leaflet_stress", "mm",
                         "position of the particle with the largest " + label + " at peak systole"),
                 {x[imax].x() * 1e3, x[imax].y() * 1e3, x[imax].z() * 1e3}, t);
          loc.region = region_name(region[imax]);
          out.push_back(loc);
        }
      }
    }
    if (has_sigma && has_fp)
      out.push_back(at(declare("cauchy_stress_check", "leaflet_stress", "1",
                               "largest relative difference between the solver's cauchy_stress "
                               "and P F^T / J at peak systole"),
                       check, t));
    Body& fb = run.fields.add_body("leaflets", "elastic_solid", b.count);
    fb.add("position", 3, "m").real = b.at("position").real;
    fb.add("max_principal_stress", 1, "Pa").real = s1;
    fb.add("von_mises_stress", 1, "Pa").real = svm;
    fb.add("leaflet_id", 1, "1", true).ints.assign(lid.begin(), lid.end());
    fb.add("region", 1, "1", true).ints.assign(region.begin(), region.end());
    if (b.has("contact_pressure"))
      fb.add("contact_pressure", 1, "Pa").real = reals(b.at("contact_pressure"));
    fb.attributes = {{"time", t}};
    return out;
  });
}

void coaptation_metrics(Run& run) {
  const std::string g = "coaptation";
  std::vector<Metric> expected{
      declare("coaptation_area", g, "mm^2",
              "anterior-leaflet mid-surface area in contact "
              "(contact pressure above the threshold, or contact flag) at peak systole"),
      declare("coaptation_length", g, "mm",
              "free-edge length coapted (mean of the two "
              "leaflets) at peak systole"),
      declare("coaptation_height", g, "mm",
              "extent of the contact region along the valve axis "
              "at peak systole"),
      declare("non_coaptation_length", g, "mm",
              "free-edge length not coapted (mean of the two "
              "leaflets) at peak systole"),
      declare("max_gap", g, "mm",
              "largest distance from a non-coapted free-edge particle to the "
              "other leaflet, less the contact distance, at peak systole")};
  run.sheet.attempt(expected, [&] {
    size_t k = require_peak(run);
    const double t = run.data.times()[k];
    double spacing = require_spacing(run, "coaptation");
    run.data.require("leaflets", {"position", "leaflet_id", "flags", "volume"}, "coaptation");
    const bool has_p = run.data.has_field("leaflets", "contact_pressure");
    VSPH_CHECK(has_p || run.data.has_field("leaflets", "contact"),
               "results.h5: body leaflets has neither contact_pressure nor contact (needed for "
               "coaptation)");
    ParticleSet set = run.data.step(k);
    const Body& b = set.body("leaflets");
    LeafletSnapshot s;
    s.x = vec3s(b.at("position"));
    s.x_ref = b.has("reference_position") ? vec3s(b.at("reference_position")) : s.x;
    s.leaflet = ints_or_zero(b, "leaflet_id");
    s.region = ints_or_zero(b, "region");
    s.flags = ints_or_zero(b, "flags");
    s.layer = ints_or_zero(b, "layer");
    s.volume = reals(b.at("volume"));
    s.contact.assign(b.count, 0);
    std::vector<double> pc = has_p ? reals(b.at("contact_pressure")) : std::vector<double>();
    std::vector<int> cf = ints_or_zero(b, "contact");
    double pmax = 0;
    for (size_t i = 0; i < b.count; ++i) {
      s.contact[i] = has_p ? pc[i] >= run.settings.contact_threshold : cf[i] != 0;
      if (has_p) pmax = std::max(pmax, pc[i]);
    }
    std::vector<Vec3> ring;
    for (size_t i = 0; i < b.count; ++i)
      if (s.flags[i] & kFlagAnnulus) ring.push_back(s.x[i]);
    Vec3 axis, centre;
    if (ring.size() >= 3) {
      PlaneFrame f = fit_plane(ring, run.geometry.valve_axis.value_or(Vec3::UnitZ()));
      axis = f.normal;
      centre = f.origin;
    } else {
      VSPH_CHECK(run.geometry.valve_axis && run.geometry.annulus_centre,
                 "no annulus-flagged leaflet particles and no valve_axis / annulus_centre");
      axis = *run.geometry.valve_axis;
      centre = *run.geometry.annulus_centre;
    }
    CoaptationParams p;
    p.spacing = spacing;
    p.coaptation_radius = run.settings.coaptation_radius;
    p.contact_distance = run.settings.contact_distance.value_or(
        run.geometry.contact_distance > 0 ? run.geometry.contact_distance : spacing);
    CoaptationResult r = coaptation(s, axis, centre, p);
    // Curve: anterior contact area at every saved step (coaptation over the cycle).
    int layers = 1;
    for (size_t i = 0; i < b.count; ++i)
      if (s.leaflet[i] == 0) layers = std::max(layers, s.layer[i] + 1);
    for (size_t j = 0; j < run.data.steps(); ++j) {
      ParticleSet sj = run.data.step(j, {"leaflet_id", "volume", "contact", "contact_pressure"});
      const Body& bj = sj.body("leaflets");
      std::vector<int> lj = ints_or_zero(bj, "leaflet_id"), cj = ints_or_zero(bj, "contact");
      std::vector<double> vj = reals(bj.at("volume"));
      double area = 0;
      for (size_t i = 0; i < bj.count; ++i) {
        bool in = has_p ? bj.at("contact_pressure").real[i] >= run.settings.contact_threshold
                        : cj[i] != 0;
        if (in && lj[i] == 0) area += vj[i] / (layers * spacing);
      }
      run.curves.set("contact_area", "mm^2", j, area * 1e6);
    }
    std::vector<Metric> out{
        at(expected[0], r.contact_area * 1e6, t), at(expected[1], r.coapted_length * 1e3, t),
        at(expected[2], r.height * 1e3, t), at(expected[3], r.uncoapted_length * 1e3, t),
        at(expected[4], r.max_gap * 1e3, t)};
    for (int lf = 0; lf < 2; ++lf)
      out.push_back(
          at(declare("non_coaptation_length_" + std::string(lf ? "posterior" : "anterior"), g, "mm",
                     std::string("free-edge length of the ") + (lf ? "posterior" : "anterior") +
                         " leaflet not coapted at peak systole"),
             r.uncoapted_per_leaflet[lf] * 1e3, t));
    if (has_p)
      out.push_back(at(declare("max_contact_pressure", g, "kPa",
                               "largest leaflet contact pressure at peak systole"),
                       pmax / 1e3, t));
    return out;
  });

  std::vector<Metric> prolapse;
  for (int r = kRegionA1; r <= kRegionP3; ++r) {
    prolapse.push_back(declare("prolapse_height_" + region_name(r), "prolapse", "mm",
                               "largest distance of region " + region_name(r) +
                                   " beyond the saddle-shaped annulus into the atrium at peak "
                                   "systole"));
    prolapse.push_back(declare("prolapse_volume_" + region_name(r), "prolapse", "mm^3",
                               "volume between region " + region_name(r) +
                                   " and the saddle-shaped annulus on the atrial side, over the "
                                   "annulus interior, at peak systole"));
  }
  run.sheet.attempt(prolapse, [&] {
    size_t k = require_peak(run);
    const double t = run.data.times()[k];
    double spacing = require_spacing(run, "prolapse");
    VSPH_CHECK(run.geometry.valve_axis,
               "no valve_axis (atrium to ventricle) in the results, "
               "particles or landmarks, and none declared");
    run.data.require("leaflets", {"position", "flags", "region"}, "prolapse");
    ParticleSet set = run.data.step(k, {"position", "flags", "region"});
    const Body& b = set.body("leaflets");
    std::vector<Vec3> x = vec3s(b.at("position"));
    std::vector<int> flags = ints_or_zero(b, "flags"), region = ints_or_zero(b, "region");
    std::vector<Vec3> ring;
    for (size_t i = 0; i < b.count; ++i)
      if (flags[i] & kFlagAnnulus) ring.push_back(x[i]);
    VSPH_CHECK(ring.size() >= 3, "no annulus-flagged leaflet particles (annulus plane)");
    // Annulus plane: least-squares fit of the annulus ring, normal atrium -> ventricle.
    PlaneFrame f = fit_plane(ring, *run.geometry.valve_axis);
    PlaneRaster raster(f, ordered_ring(f, ring), run.settings.raster_cell.value_or(spacing / 4));
    const AnnulusSaddle saddle(f, ring);
    std::vector<Metric> out;
    for (size_t m = 0; m < prolapse.size(); m += 2) {
      int r = kRegionA1 + static_cast<int>(m / 2);
      std::vector<Vec3> pts;
      std::vector<double> beyond;  // atrial of the annulus at the particle's azimuth (> 0)
      double h = 0;
      for (size_t i = 0; i < b.count; ++i)
        if (region[i] == r && !(flags[i] & kFlagAnnulus)) {
          pts.push_back(x[i]);
          beyond.push_back(saddle.height_at(x[i]) - f.height(x[i]));
          h = std::max(h, beyond.back());
        }
      if (pts.empty()) {
        Metric a = prolapse[m], v = prolapse[m + 1];
        a.status = v.status = "not_computed";
        a.reason = a.name + ": no leaflet particle of region " + region_name(r);
        v.reason = v.name + ": no leaflet particle of region " + region_name(r);
        out.push_back(a);
        out.push_back(v);
        continue;
      }
      out.push_back(at(prolapse[m], h * 1e3, t));
      out.push_back(
          at(prolapse[m + 1],
             raster.volume_beyond(pts, beyond, run.settings.footprint_factor * spacing) * 1e9, t));
    }
    return out;
  });
}

}  // namespace vsph::metrics
