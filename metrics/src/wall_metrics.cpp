// Wall-shear indices per wall particle over the declared cycle and their area fractions per
// anatomical region.
#include <cmath>
#include <map>

#include "valvesph/core/check.hpp"
#include "valvesph/metrics/metrics_stage.hpp"
#include "valvesph/metrics/statistics.hpp"
#include "valvesph/metrics/wall_shear.hpp"

namespace vsph::metrics {

namespace {

Metric with(Metric m, json value, std::optional<double> t,
            std::optional<std::pair<double, double>> w) {
  m.value = std::move(value);
  m.time = t;
  m.window = w;
  return m;
}

}  // namespace

void wall_shear_metrics(Run& run) {
  const std::string g = "wall_shear";
  const auto& times = run.data.times();
  Metric ps_max = declare("pswss_max", g, "Pa",
                          "largest wall shear stress magnitude over the "
                          "wall at peak systole");
  Metric ps_mean = declare("pswss_mean", g, "Pa",
                           "area-weighted mean wall shear stress "
                           "magnitude at peak systole");
  std::vector<Metric> cyc{
      declare("tawss_mean", g, "Pa",
              "area-weighted mean of TAWSS = (1/T) int |wss| dt over the "
              "cycle (trapezoid on the saved times)"),
      declare("osi_mean", g, "1",
              "area-weighted mean of OSI = (1 - |int wss dt| / int |wss| dt) "
              "/ 2 over the cycle"),
      declare("ecap_mean", g, "1/Pa", "area-weighted mean of ECAP = OSI / TAWSS over the cycle"),
      declare("rrt_mean", g, "1/Pa", "area-weighted mean of RRT = 1 / ((1 - 2 OSI) TAWSS)")};
  const Settings& s = run.settings;
  auto pct = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  auto fractions = [&](const std::string& scope) {
    return std::vector<Metric>{declare("area_fraction_low_tawss_" + scope, g, "%",
                                       "share of the " + scope + " wall area with TAWSS below " +
                                           pct(s.tawss_low) + " Pa"),
                               declare("area_fraction_high_tawss_" + scope, g, "%",
                                       "share of the " + scope + " wall area with TAWSS above " +
                                           pct(s.tawss_high) + " Pa"),
                               declare("area_fraction_high_ecap_" + scope, g, "%",
                                       "share of the " + scope + " wall area with ECAP above " +
                                           pct(s.ecap_high) + " 1/Pa")};
  };
  std::string err;
  try {
    run.data.require("wall", {"position", "wss"}, "wall shear metrics");
  } catch (const Error& e) {
    err = e.what();
  }
  if (!err.empty()) {
    std::vector<Metric> all{ps_max, ps_mean};
    for (auto& m : cyc) all.push_back(m);
    for (auto& m : fractions("all")) all.push_back(m);
    run.sheet.fail(all, err);
    return;
  }
  ParticleSet first =
      run.data.step(run.peak_step.value_or(0), {"position", "volume", "layer", "region", "wss"});
  const Body& wb = first.body("wall");
  std::vector<int> layer = ints_or_zero(wb, "layer"), region = ints_or_zero(wb, "region");
  // Area weights: wall particles facing the lumen (layer 0), each weighted by its volume.
  std::vector<double> w(wb.count, 1.0);
  if (wb.has("volume")) w = reals(wb.at("volume"));
  for (size_t i = 0; i < wb.count; ++i)
    if (layer[i] != 0) w[i] = 0.0;
  std::vector<double> mag(wb.count);
  std::vector<Vec3> wss0 = vec3s(wb.at("wss"));
  for (size_t i = 0; i < wb.count; ++i) mag[i] = wss0[i].norm();
  run.sheet.attempt({ps_max, ps_mean}, [&] {
    VSPH_CHECK(run.peak_step, "peak systole is unknown");
    double t = times[*run.peak_step], mx = 0;
    for (size_t i = 0; i < wb.count; ++i)
      if (w[i] > 0) mx = std::max(mx, mag[i]);
    return std::vector<Metric>{with(ps_max, mx, t, {}),
                               with(ps_mean, weighted_mean(mag, w), t, {})};
  });
  std::vector<Metric> expected = cyc;
  for (auto& m : fractions("all")) expected.push_back(m);
  run.sheet.attempt(expected, [&] {
    auto win = run.require_cycle();
    std::vector<Node> nodes = window_nodes(times, win.first, win.second);
    std::map<size_t, std::vector<Vec3>> steps;
    for (const Node& n : nodes)
      for (size_t k : {n.k0, n.k1})
        if (!steps.count(k)) {
          ParticleSet set = run.data.step(k, {"wss"});
          const Body& b = set.body("wall");
          VSPH_CHECK(b.count == wb.count, "wall particle count changes at step " << k);
          steps[k] = vec3s(b.at("wss"));
        }
    std::vector<double> tawss(wb.count), osi(wb.count), ecap(wb.count), rrt(wb.count);
    std::vector<Vec3> hist(times.size(), Vec3::Zero());
    for (size_t i = 0; i < wb.count; ++i) {
      for (auto& [k, v] : steps) hist[k] = v[i];
      WssIndices x = wss_indices(nodes, hist);
      tawss[i] = x.tawss;
      osi[i] = x.osi;
      ecap[i] = x.ecap;
      rrt[i] = x.rrt;
    }
    std::vector<Metric> out;
    // Means over particles with finite values (ECAP and RRT are infinite where TAWSS is 0).
    auto finite_mean = [&](const std::vector<double>& v) {
      std::vector<double> vv, ww;
      for (size_t i = 0; i < v.size(); ++i)
        if (std::isfinite(v[i]) && w[i] > 0) vv.push_back(v[i]), ww.push_back(w[i]);
      return weighted_mean(vv, ww);
    };
    out.push_back(with(cyc[0], finite_mean(tawss), {}, win));
    out.push_back(with(cyc[1], finite_mean(osi), {}, win));
    out.push_back(with(cyc[2], finite_mean(ecap), {}, win));
    out.push_back(with(cyc[3], finite_mean(rrt), {}, win));
    std::map<std::string, std::vector<size_t>> scopes;
    for (size_t i = 0; i < wb.count; ++i) {
      if (w[i] <= 0) continue;
      scopes["all"].push_back(i);
      if (region[i] != kRegionNone) scopes[region_name(region[i])].push_back(i);
    }
    for (auto& [scope, idx] : scopes) {
      double tot = 0, lo = 0, hi = 0, ec = 0;
      for (size_t i : idx) {
        tot += w[i];
        lo += tawss[i] < s.tawss_low ? w[i] : 0.0;
        hi += tawss[i] > s.tawss_high ? w[i] : 0.0;
        ec += ecap[i] > s.ecap_high ? w[i] : 0.0;
      }
      std::vector<Metric> f = fractions(scope);
      out.push_back(with(f[0], 100 * lo / tot, {}, win));
      out.push_back(with(f[1], 100 * hi / tot, {}, win));
      out.push_back(with(f[2], 100 * ec / tot, {}, win));
    }
    Body& fb = run.fields.add_body("wall", "boundary", wb.count);
    fb.add("position", 3, "m").real = wb.at("position").real;
    fb.add("pswss", 1, "Pa").real = mag;
    fb.add("tawss", 1, "Pa").real = tawss;
    fb.add("osi", 1, "1").real = osi;
    fb.add("ecap", 1, "1/Pa").real = ecap;
    fb.add("rrt", 1, "1/Pa").real = rrt;
    fb.add("region", 1, "1", true).ints.assign(region.begin(), region.end());
    return out;
  });
}

}  // namespace vsph::metrics
