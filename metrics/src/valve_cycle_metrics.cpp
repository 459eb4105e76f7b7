// The valve's cycle: each mechanical leaflet's opening angle (step scalar valve_angle_deg) with
// its opening, fully-open and closing times, and the signed flow through the valve plane split
// into forward, regurgitant, closing and leakage volumes, with the regurgitant fraction.
#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/metrics/metrics_stage.hpp"
#include "valvesph/metrics/time_series.hpp"

namespace vsph::metrics {

namespace {

Metric listed(Metric m, std::vector<double> v, std::pair<double, double> w) {
  m.value = std::move(v);
  m.window = w;
  return m;
}

Metric over(Metric m, double v, std::pair<double, double> w) {
  m.value = v;
  m.window = w;
  return m;
}

// Each leaflet's angle (deg) per saved step; throws naming the step that is not a list of
// numbers with the first step's length.
std::vector<std::vector<double>> leaflet_angles(const ResultsData& data) {
  VSPH_CHECK(data.has_scalar("valve_angle_deg"), "results have no step scalar valve_angle_deg");
  std::vector<std::vector<double>> out;
  for (size_t k = 0; k < data.steps(); ++k) {
    const json& v = data.scalars(k)["valve_angle_deg"];
    VSPH_CHECK(v.is_array() && !v.empty() && (k == 0 || v.size() == out.size()),
               "step scalar valve_angle_deg at step " << k << " is not a list of "
                                                      << (k ? out.size() : 1) << "+ numbers");
    out.resize(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
      VSPH_CHECK(v[i].is_number(), "step scalar valve_angle_deg at step " << k << ": entry " << i
                                                                          << " is not a number");
      out[i].push_back(v[i].get<double>());
    }
  }
  return out;
}

// The stops (deg) every leaflet turns between (the mechanical_valve body's attributes).
std::pair<double, double> leaflet_stops(const json& a) {
  auto number = [&](const char* key) {
    VSPH_CHECK(a.is_object() && a.contains(key) && a[key].is_number(),
               "results.h5: body mechanical_valve has no attribute " << key);
    return a[key].get<double>();
  };
  const double lo = number("angle_closed_deg"), hi = number("angle_open_deg");
  VSPH_CHECK(lo < hi, "results.h5: body mechanical_valve: angle_closed_deg "
                          << lo << " is not below angle_open_deg " << hi);
  return {lo, hi};
}

struct LeafletTimes {
  std::vector<double> opening, fully_open, closing;  // s after the cycle start
};

// Per leaflet: first rise above `open_level` in the cycle, the first rise above `full_level`
// and first fall below `open_level` after it; throws naming the leaflet that lacks one.
LeafletTimes leaflet_times(const std::vector<double>& t, const std::vector<std::vector<double>>& a,
                           double open_level, double full_level) {
  LeafletTimes out;
  for (size_t i = 0; i < a.size(); ++i) {
    auto to = first_crossing(t, a[i], open_level, true);
    VSPH_CHECK(to,
               "leaflet " << i + 1 << " never rises above " << open_level << " deg in the cycle");
    std::vector<double> tt{*to}, aa{open_level};
    for (size_t k = 0; k < t.size(); ++k)
      if (t[k] > *to) tt.push_back(t[k]), aa.push_back(a[i][k]);
    auto tf = first_crossing(tt, aa, full_level, true);
    VSPH_CHECK(tf, "leaflet " << i + 1 << " never reaches " << full_level
                              << " deg (fully open) in the cycle");
    auto tc = first_crossing(tt, aa, open_level, false);
    VSPH_CHECK(tc, "leaflet " << i + 1 << " does not fall below " << open_level
                              << " deg after opening in the cycle");
    out.opening.push_back(*to - t.front());
    out.fully_open.push_back(*tf - t.front());
    out.closing.push_back(*tc - t.front());
  }
  return out;
}

}  // namespace

void valve_cycle_metrics(Run& run) {
  const auto& times = run.data.times();
  const double f = run.settings.leaflet_open_fraction;
  const std::string pct = std::to_string(static_cast<int>(std::round(100 * f)));
  const bool mechanical =
      run.data.has_body("mechanical_valve") || run.data.has_scalar("valve_angle_deg");
  std::vector<std::vector<double>> angles;
  std::string angle_error;
  std::pair<double, double> stops{0, 0};
  try {
    angles = leaflet_angles(run.data);
    stops = leaflet_stops(run.geometry.mechanical_valve);
  } catch (const Error& e) {
    angle_error = e.what();
  }
  const double open_level = stops.first + f * (stops.second - stops.first);
  const double full_level = stops.second - f * (stops.second - stops.first);
  auto [a, b] = run.search_window();

  if (mechanical) {
    Metric ang = declare("valve_opening_angle_max", "orifice", "deg",
                         "largest mechanical leaflet opening angle in the cycle, per leaflet "
                         "(step scalar valve_angle_deg)");
    // The angle's own curves and maximum need no stops.
    run.sheet.attempt({ang}, [&] {
      std::vector<std::vector<double>> v = leaflet_angles(run.data);
      std::vector<double> best;
      for (size_t i = 0; i < v.size(); ++i) {
        best.push_back(-1e9);
        for (size_t k = 0; k < times.size(); ++k) {
          run.curves.set("valve_angle_" + std::to_string(i + 1), "deg", k, v[i][k]);
          if (times[k] >= a && times[k] <= b) best[i] = std::max(best[i], v[i][k]);
        }
      }
      return std::vector<Metric>{listed(ang, best, {a, b})};
    });
    const std::string span =
        " of the span between the stops (angle_closed_deg, angle_open_deg; "
        "metrics.leaflet_open_fraction), interpolated between saved steps";
    Metric to = declare("leaflet_opening_time", "timing", "s",
                        "per leaflet, s after the cycle start: first rise of the angle above the "
                        "closed stop + " +
                            pct + " %" + span);
    Metric tf = declare("leaflet_fully_open_time", "timing", "s",
                        "per leaflet, s after the cycle start: first rise of the angle above the "
                        "open stop - " +
                            pct + " %" + span + ", after its opening");
    Metric tc = declare("leaflet_closing_time", "timing", "s",
                        "per leaflet, s after the cycle start: first fall of the angle below the "
                        "closed stop + " +
                            pct + " %" + span + ", after its opening");
    run.sheet.attempt({to, tf, tc}, [&] {
      VSPH_CHECK(angle_error.empty(), angle_error);
      auto w = run.require_cycle();
      std::vector<Node> nodes = window_nodes(times, w.first, w.second);
      std::vector<std::vector<double>> an;
      for (const auto& s : angles) an.push_back(at_nodes(nodes, s));
      LeafletTimes lt = leaflet_times(node_times(nodes), an, open_level, full_level);
      return std::vector<Metric>{listed(to, lt.opening, w), listed(tf, lt.fully_open, w),
                                 listed(tc, lt.closing, w)};
    });
  }

  // Backflow through the valve plane (flow positive downstream), ISO 5840-2 terms.
  Metric fv = declare("forward_volume", "regurgitation", "mL",
                      "time integral of the forward (downstream) part of the flow through the "
                      "valve plane over the cycle");
  Metric rv = declare("regurgitant_volume", "regurgitation", "mL",
                      "time integral of the backflow through the valve plane over the cycle "
                      "(closing + leakage volume + backflow while a leaflet opens)");
  Metric rf = declare("regurgitant_fraction", "regurgitation", "%",
                      "regurgitant volume / forward volume (Zoghbi et al. 2009)");
  Metric cv = declare("closing_volume", "regurgitation", "mL",
                      "backflow through the valve plane from the cycle's peak forward flow until "
                      "every leaflet is below the closed stop + " +
                          pct + " % of its span (ISO 5840-2: the valve's closure)");
  Metric lv = declare("leakage_volume", "regurgitation", "mL",
                      "backflow through the valve plane while every leaflet is below the closed "
                      "stop + " +
                          pct +
                          " % of its span (ISO 5840-2: leakage through the closed "
                          "valve)");
  auto flow = [&]() -> const std::vector<double>& {
    VSPH_CHECK(run.geometry.valve_plane(run.settings),
               "no valve plane: declare metrics.valve_plane, or the results need a "
               "mechanical_valve body with housing attributes (centre, axis, diameter)");
    auto it = run.plane_flow.find("valve");
    VSPH_CHECK(it != run.plane_flow.end(),
               "the valve plane could not be sampled (see flow_rate_peak_valve)");
    return it->second;
  };
  std::vector<double> t, q;  // the cycle's nodes and the flow there (m^3/s)
  run.sheet.attempt({fv, rv, rf}, [&] {
    const std::vector<double>& qs = flow();
    auto w = run.require_cycle();
    std::vector<Node> nodes = window_nodes(times, w.first, w.second);
    std::vector<double> tn = node_times(nodes), qn = at_nodes(nodes, qs);
    const double fwd = part_integral(tn, qn, +1), back = part_integral(tn, qn, -1);
    VSPH_CHECK(fwd > 0, "no forward flow through the valve plane in the cycle");
    t = tn, q = qn;
    // RF = RV / FV (Zoghbi et al. 2009, prosthetic regurgitation).
    return std::vector<Metric>{over(fv, fwd * 1e6, w), over(rv, back * 1e6, w),
                               over(rf, 100.0 * back / fwd, w)};
  });
  run.sheet.attempt({cv, lv}, [&] {
    VSPH_CHECK(!q.empty(), "no valve-plane flow in the cycle (see regurgitant_volume)");
    VSPH_CHECK(angle_error.empty(), angle_error << " (closing and leakage need the leaflets)");
    std::vector<Node> nodes = window_nodes(times, t.front(), t.back());
    std::vector<std::vector<double>> an;
    std::vector<double> breaks;
    for (const auto& s : angles) {
      an.push_back(at_nodes(nodes, s));
      for (double c : crossings(t, an.back(), open_level)) breaks.push_back(c);
    }
    auto closed = [&](double at) {
      for (const auto& s : an)
        if (value_at(t, s, at) >= open_level) return false;
      return true;
    };
    const double tp = t[argmax(q)];
    // Closure: the first time after the peak forward flow that every leaflet is closed.
    double tcl = tp;
    for (size_t i = 0; i < an.size(); ++i) {
      if (value_at(t, an[i], tp) < open_level) continue;
      std::vector<double> tt{tp}, aa{value_at(t, an[i], tp)};
      for (size_t k = 0; k < t.size(); ++k)
        if (t[k] > tp) tt.push_back(t[k]), aa.push_back(an[i][k]);
      auto c = first_crossing(tt, aa, open_level, false);
      VSPH_CHECK(c, "leaflet " << i + 1 << " does not close after the peak forward flow (t = " << tp
                               << " s)");
      tcl = std::max(tcl, *c);
    }
    breaks.push_back(tp), breaks.push_back(tcl);
    const double closing =
        part_integral(t, q, -1, breaks, [&](double m) { return m > tp && m < tcl; });
    const double leak = part_integral(t, q, -1, breaks, closed);
    return std::vector<Metric>{over(cv, closing * 1e6, {tp, tcl}),
                               over(lv, leak * 1e6, {t.front(), t.back()})};
  });
}

}  // namespace vsph::metrics
