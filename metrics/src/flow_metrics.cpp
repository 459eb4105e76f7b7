// Flow through openings, declared planes and the valve plane, pressure drop, jet velocity,
// Doppler velocity index, acceleration time, EOA (continuity and Gorlin).
#include <cmath>
#include <map>
#include <optional>

#include "valvesph/core/check.hpp"
#include "valvesph/core/units.hpp"
#include "valvesph/metrics/metrics_stage.hpp"
#include "valvesph/metrics/time_series.hpp"

namespace vsph::metrics {

namespace {

Metric at(Metric m, json value, double t) {
  m.value = std::move(value);
  m.time = t;
  return m;
}

Metric over(Metric m, json value, std::pair<double, double> w) {
  m.value = std::move(value);
  m.window = w;
  return m;
}

struct PlaneSeries {
  Plane plane;
  std::string role;
  std::string kind;  // an opening's "inlet" / "outlet"; "" for a declared plane
  std::vector<double> flow, pressure, vmax;
  std::string error;
};

std::vector<PlaneSeries> all_planes(const Run& run) {
  std::vector<PlaneSeries> out;
  for (const json& o : run.geometry.openings) {
    PlaneSeries p;
    p.plane.name = o["name"].get<std::string>();
    Vec3 c(o["centre"][0].get<double>(), o["centre"][1].get<double>(),
           o["centre"][2].get<double>());
    Vec3 n(o["normal"][0].get<double>(), o["normal"][1].get<double>(),
           o["normal"][2].get<double>());
    // Openings' normals point out of the lumen: sample inside; inflow counts positive at inlets.
    p.plane.centre = c - run.settings.opening_offset * n;
    p.plane.normal = o["kind"] == "inlet" ? Vec3(-n) : n;
    p.plane.radius = 1.1 * o["radius"].get<double>();
    p.role = "opening";
    p.kind = o["kind"].get<std::string>();
    out.push_back(p);
  }
  const size_t n_openings = out.size();
  for (size_t i = 0; i < run.settings.planes.size(); ++i) {
    for (size_t o = 0; o < n_openings; ++o)
      VSPH_CHECK(out[o].plane.name != run.settings.planes[i].name,
                 "metrics.planes[" << i << "].name: '" << run.settings.planes[i].name
                                   << "' is also the name of an opening");
    out.push_back({run.settings.planes[i], run.settings.plane_roles[i], "", {}, {}, {}, {}});
  }
  // The valve plane (declared or the mechanical housing), for the regurgitant volumes.
  if (auto vp = run.geometry.valve_plane(run.settings)) {
    for (const PlaneSeries& p : out)
      VSPH_CHECK(p.plane.name != "valve",
                 "metrics.planes: a plane is named 'valve', the name of the valve plane's flow");
    vp->name = "valve";
    out.push_back({*vp, "valve", "", {}, {}, {}, {}});
  }
  return out;
}

// The saved step of the series' largest value inside [a, b]; throws if none is inside.
size_t peak_in(const std::vector<double>& times, const std::vector<double>& v, double a, double b) {
  size_t best = times.size();
  for (size_t k = 0; k < times.size(); ++k)
    if (times[k] >= a && times[k] <= b && (best == times.size() || v[k] > v[best])) best = k;
  VSPH_CHECK(best < times.size(), "no saved step inside [" << a << ", " << b << "] s");
  return best;
}

// Time-weighted mean of a series over [a, b].
double window_mean(const std::vector<double>& times, const std::vector<double>& v, double a,
                   double b) {
  std::vector<Node> nodes = window_nodes(times, a, b);
  return trapezoid(node_times(nodes), at_nodes(nodes, v)) / (b - a);
}

}  // namespace

void flow_metrics(Run& run) {
  const auto& times = run.data.times();
  std::vector<PlaneSeries> planes = all_planes(run);
  std::string fluid_error;
  try {
    run.data.require("fluid", {"position", "velocity"}, "flow rates");
    VSPH_CHECK(run.data.has_field("fluid", "volume") ||
                   (run.data.has_field("fluid", "mass") && run.data.has_field("fluid", "density")),
               "results.h5: body fluid has neither volume nor mass and density (needed for flow "
               "rates)");
    VSPH_CHECK(run.geometry.spacing > 0, "no particle spacing (needed for the plane slab)");
    VSPH_CHECK(!planes.empty(), "no openings in the results or particles and no metrics.planes");
  } catch (const Error& e) {
    fluid_error = e.what();
  }
  const bool has_p = run.data.has_field("fluid", "pressure");
  const double slab = run.settings.slab_factor * run.geometry.spacing;
  if (fluid_error.empty()) {
    for (size_t k = 0; k < times.size(); ++k) {
      ParticleSet set =
          run.data.step(k, {"position", "velocity", "volume", "mass", "density", "pressure"});
      // The fluid with its inlet/outlet buffer particles: together they fill the lumen.
      std::vector<double> pos, vel, vol, pre;
      for (const char* name : {"fluid", "inlet_buffer", "outlet_buffer"}) {
        if (!set.has(name)) continue;
        const Body& b = set.body(name);
        if (!b.has("position") || !b.has("velocity")) continue;
        if (!b.has("volume") && !(b.has("mass") && b.has("density"))) continue;
        if (has_p && !b.has("pressure")) continue;
        pos.insert(pos.end(), b.at("position").real.begin(), b.at("position").real.end());
        vel.insert(vel.end(), b.at("velocity").real.begin(), b.at("velocity").real.end());
        for (size_t i = 0; i < b.count; ++i)
          vol.push_back(b.has("volume") ? b.at("volume").real[i]
                                        : b.at("mass").real[i] / b.at("density").real[i]);
        if (has_p)
          pre.insert(pre.end(), b.at("pressure").real.begin(), b.at("pressure").real.end());
      }
      for (PlaneSeries& p : planes) {
        if (!p.error.empty()) continue;
        try {
          PlaneSample s = sample_plane(p.plane, slab, pos, vel, vol, has_p ? &pre : nullptr);
          p.flow.push_back(s.flow);
          p.pressure.push_back(s.pressure);
          p.vmax.push_back(s.max_velocity);
          run.curves.set("flow_" + p.plane.name, "mL/s", k, s.flow * 1e6);
          if (has_p)
            run.curves.set("pressure_" + p.plane.name, "mmHg", k, s.pressure / units::kMmHg);
        } catch (const Error& e) {
          p.error = std::string(e.what()) + " at t = " + std::to_string(times[k]) + " s";
        }
      }
    }
  }
  auto [a, b] = run.search_window();
  for (const PlaneSeries& p : planes)
    if (fluid_error.empty() && p.error.empty()) run.plane_flow[p.plane.name] = p.flow;
  for (PlaneSeries& p : planes) {
    const std::string& n = p.plane.name;
    Metric peak = declare("flow_rate_peak_" + n, "flow", "mL/s",
                          "largest flow rate through " + n +
                              " in the cycle (along its normal; "
                              "into the lumen at an inlet)");
    Metric vol = declare("flow_volume_" + n, "flow", "mL",
                         "time integral of the flow rate through " + n +
                             " over the cycle "
                             "(trapezoid on the saved times)");
    std::string err = !fluid_error.empty() ? fluid_error : p.error;
    if (!err.empty()) {
      run.sheet.fail({peak, vol}, err);
      continue;
    }
    run.sheet.attempt({peak}, [&] {
      size_t best = times.size();
      for (size_t k = 0; k < times.size(); ++k)
        if (times[k] >= a && times[k] <= b && (best == times.size() || p.flow[k] > p.flow[best]))
          best = k;
      return std::vector<Metric>{at(peak, p.flow[best] * 1e6, times[best])};
    });
    run.sheet.attempt({vol}, [&] {
      auto w = run.require_cycle();
      std::vector<Node> nodes = window_nodes(times, w.first, w.second);
      return std::vector<Metric>{
          over(vol, trapezoid(node_times(nodes), at_nodes(nodes, p.flow)) * 1e6, w)};
    });
  }

  // Outflow split: each outlet's share of the volume leaving through all outlets in the cycle.
  std::vector<PlaneSeries*> outlets;
  for (PlaneSeries& p : planes)
    if (p.kind == "outlet") outlets.push_back(&p);
  if (outlets.size() > 1) {
    std::vector<Metric> shares;
    for (PlaneSeries* p : outlets)
      shares.push_back(declare(
          "outflow_share_" + p->plane.name, "flow", "%",
          "share of the cycle's outflow volume (all outlets) leaving through " + p->plane.name));
    run.sheet.attempt(shares, [&] {
      VSPH_CHECK(fluid_error.empty(), fluid_error);
      auto w = run.require_cycle();
      std::vector<Node> nodes = window_nodes(times, w.first, w.second);
      std::vector<double> vol;
      double total = 0.0;
      for (PlaneSeries* p : outlets) {
        VSPH_CHECK(p->error.empty(), p->error);
        vol.push_back(trapezoid(node_times(nodes), at_nodes(nodes, p->flow)));
        total += vol.back();
      }
      VSPH_CHECK(total > 0.0,
                 "no net outflow through the outlets in the cycle (" << total * 1e6 << " mL)");
      std::vector<Metric> out;
      for (size_t i = 0; i < outlets.size(); ++i)
        out.push_back(over(shares[i], 100.0 * vol[i] / total, w));
      return out;
    });
  }

  // Pressure drop between the first upstream and the first downstream plane.
  auto role = [&](const std::string& r) -> PlaneSeries* {
    for (PlaneSeries& p : planes)
      if (p.role == r) return &p;
    return nullptr;
  };
  PlaneSeries* up = role("upstream");
  PlaneSeries* down = role("downstream");
  PlaneSeries* vc = role("vena_contracta") ? role("vena_contracta") : down;
  auto need = [&](PlaneSeries* p, const std::string& what, bool pressure) {
    VSPH_CHECK(fluid_error.empty(), fluid_error);
    VSPH_CHECK(p, "no metrics.planes entry with role " << what);
    VSPH_CHECK(p->error.empty(), p->error);
    VSPH_CHECK(!pressure || has_p, "results.h5: body fluid has no field pressure");
  };
  Metric dp_peak = declare("pressure_drop_peak", "pressure", "mmHg",
                           "largest difference of the area-averaged pressures on the upstream "
                           "and downstream planes in the cycle");
  Metric dp_mean = declare("pressure_drop_mean", "pressure", "mmHg",
                           "time mean of the pressure drop over the forward-flow period of the "
                           "cycle");
  Metric vjet = declare("peak_jet_velocity", "pressure", "m/s",
                        "largest velocity along the normal on the vena contracta plane in the "
                        "cycle");
  Metric bern = declare("bernoulli_pressure_drop", "pressure", "mmHg",
                        "simplified Bernoulli 4 v^2 (v in m/s) of the peak jet velocity");
  Metric eoa_c = declare("eoa_continuity", "orifice", "cm^2",
                         "flow rate / largest velocity on the vena contracta plane at peak "
                         "systole (continuity)");
  Metric eoa_g = declare("eoa_gorlin", "orifice", "cm^2", "");
  eoa_g.definition = "Gorlin: mean forward flow (mL/s) / (" +
                     std::to_string(run.settings.gorlin_constant).substr(0, 4) +
                     " sqrt(mean pressure drop in mmHg)) over the forward-flow period";
  std::vector<double> dp;
  run.sheet.attempt({dp_peak}, [&] {
    need(up, "upstream", true);
    need(down, "downstream", true);
    size_t best = times.size();
    for (size_t k = 0; k < times.size(); ++k) {
      dp.push_back(up->pressure[k] - down->pressure[k]);
      run.curves.set("pressure_drop", "mmHg", k, dp[k] / units::kMmHg);
      if (times[k] >= a && times[k] <= b && (best == times.size() || dp[k] > dp[best])) best = k;
    }
    return std::vector<Metric>{at(dp_peak, dp[best] / units::kMmHg, times[best])};
  });
  std::optional<size_t> jet_step;
  run.sheet.attempt({vjet, bern}, [&] {
    need(vc, "vena_contracta (or downstream)", false);
    for (size_t k = 0; k < times.size(); ++k)
      run.curves.set("peak_jet_velocity", "m/s", k, vc->vmax[k]);
    const size_t best = peak_in(times, vc->vmax, a, b);
    jet_step = best;
    double v = vc->vmax[best];
    // Simplified Bernoulli: dp [mmHg] = 4 v^2, v in m/s (Hatle & Angelsen 1979).
    return std::vector<Metric>{at(vjet, v, times[best]), at(bern, 4.0 * v * v, times[best])};
  });
  Metric dvi = declare("doppler_velocity_index", "pressure", "1",
                       "largest velocity along the normal on the upstream (LVOT) plane / the peak "
                       "jet velocity, each its cycle maximum (Zoghbi et al. 2009, JASE 22:975)");
  run.sheet.attempt({dvi}, [&] {
    need(up, "upstream", false);
    VSPH_CHECK(jet_step, "no peak jet velocity (see peak_jet_velocity)");
    const size_t k = peak_in(times, up->vmax, a, b);
    // DVI = V_LVOT / V_jet (Zoghbi et al. 2009, prosthetic valve recommendations).
    return std::vector<Metric>{at(dvi, up->vmax[k] / vc->vmax[*jet_step], times[k])};
  });
  run.sheet.attempt({eoa_c}, [&] {
    need(vc, "vena_contracta (or downstream)", false);
    VSPH_CHECK(run.peak_step, "peak systole is unknown");
    size_t k = *run.peak_step;
    VSPH_CHECK(vc->vmax[k] > 0,
               "no forward velocity on plane " << vc->plane.name << " at peak systole");
    // Continuity: EOA = Q / v_vc (Baumgartner et al. 2009, EAE/ASE recommendations).
    return std::vector<Metric>{at(eoa_c, vc->flow[k] / vc->vmax[k] * 1e4, times[k])};
  });
  // The forward-flow period on the vena contracta plane: from its flow's first rise above
  // closed_area_fraction x its cycle maximum to the next fall below it (or the cycle's end).
  auto forward_period = [&] {
    need(vc, "vena_contracta (or downstream)", false);
    auto w = run.require_cycle();
    std::vector<Node> nodes = window_nodes(times, w.first, w.second);
    std::vector<double> t = node_times(nodes), q = at_nodes(nodes, vc->flow);
    double qmax = q[argmax(q)];
    VSPH_CHECK(qmax > 0, "no forward flow through plane " << vc->plane.name << " in the cycle");
    double level = run.settings.closed_fraction * qmax;
    double f0 = q.front() >= level ? t.front() : *first_crossing(t, q, level, true);
    std::vector<double> tt, qq;
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] > f0) tt.push_back(t[i]), qq.push_back(q[i]);
    auto fc = first_crossing(tt, qq, level, false);
    return std::make_pair(f0, fc ? *fc : t.back());
  };
  run.sheet.attempt({dp_mean, eoa_g}, [&] {
    need(vc, "vena_contracta (or downstream)", false);
    VSPH_CHECK(!dp.empty(), "no pressure drop (see pressure_drop_peak)");
    const auto [f0, f1] = forward_period();
    double qm = window_mean(times, vc->flow, f0, f1);
    double dpm = window_mean(times, dp, f0, f1) / units::kMmHg;
    std::vector<Metric> out{over(dp_mean, dpm, {f0, f1})};
    VSPH_CHECK(dpm > 0, "mean pressure drop " << dpm << " mmHg is not positive (Gorlin)");
    // Gorlin & Gorlin 1951: EOA [cm^2] = Q [mL/s] / (C sqrt(dp [mmHg])).
    out.push_back(
        over(eoa_g, qm * 1e6 / (run.settings.gorlin_constant * std::sqrt(dpm)), {f0, f1}));
    return out;
  });
  Metric acc = declare("acceleration_time", "pressure", "ms",
                       "time from the onset of forward flow (the forward-flow period's start) to "
                       "the peak jet velocity (Zoghbi et al. 2009)");
  Metric acc_r = declare("acceleration_time_ratio", "pressure", "1",
                         "acceleration time / ejection time (the forward-flow period's length; "
                         "Zoghbi et al. 2009)");
  run.sheet.attempt({acc, acc_r}, [&] {
    VSPH_CHECK(jet_step, "no peak jet velocity (see peak_jet_velocity)");
    const auto [f0, f1] = forward_period();
    const double tj = times[*jet_step];
    VSPH_CHECK(tj >= f0 && tj <= f1,
               "the peak jet velocity (t = " << tj << " s) lies outside the forward-flow period ["
                                             << f0 << ", " << f1 << "] s");
    // AT: onset of ejection to peak velocity; AT / ET (Zoghbi et al. 2009, Table 8).
    return std::vector<Metric>{over(acc, 1e3 * (tj - f0), {f0, tj}),
                               over(acc_r, (tj - f0) / (f1 - f0), {f0, f1})};
  });
}

}  // namespace vsph::metrics
