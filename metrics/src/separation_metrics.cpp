// Leaflet interpenetration over the cycle (group "penetration"): the check that no
// leaflet passes through another, itself or a chord, measured at every saved step.
#include <cstdio>

#include "valvesph/core/check.hpp"
#include "valvesph/metrics/metrics_stage.hpp"
#include "valvesph/metrics/separation.hpp"

namespace vsph::metrics {

namespace {

std::string mm(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g mm", v * 1e3);
  return b;
}

// The smallest distance and the most particles inside over the steps, with their times.
struct Extreme {
  bool any = false;
  double min_distance = 0, min_time = 0, most_time = 0;
  size_t most_inside = 0;
  void take(double d, size_t inside, double t) {
    if (!any || d < min_distance) min_distance = d, min_time = t;
    if (!any || inside > most_inside) most_inside = inside, most_time = t;
    any = true;
  }
};

}  // namespace

void separation_metrics(Run& run) {
  const double spacing = run.geometry.spacing;
  const double dc = run.settings.contact_distance.value_or(
      run.geometry.contact_distance > 0 ? run.geometry.contact_distance : spacing);
  const double exclusion = run.settings.neighbour_exclusion.value_or(3.0 * spacing);
  const double frac = run.settings.penetration_fraction;
  const std::string g = "penetration";
  const std::string inside = "closer than " + mm(frac * dc) + " (" +
                             std::to_string(frac).substr(0, 4) + " x the contact distance " +
                             mm(dc) + ")";
  const std::string cap = "; " + mm(2 * dc) +
                          " (twice the contact distance) when nothing "
                          "comes closer";
  const std::string self_who =
      "non-neighbouring particles of one leaflet (farther than " + mm(exclusion) +
      " apart in the reference: the reference_position field, else the first saved step)";
  Metric lmin = declare("leaflet_separation_min", g, "mm",
                        "smallest distance between particles of different leaflets (pairs with a "
                        "prescribed annulus particle skipped: the leaflets meet there at the "
                        "commissures) over the saved steps of the cycle; touching leaflets sit at "
                        "the contact distance " +
                            mm(dc) + cap);
  Metric lcount = declare("leaflet_penetration_particles_max", g, "1",
                          "largest number of leaflet particles at one saved step " + inside +
                              " to a particle of another leaflet");
  Metric smin =
      declare("self_separation_min", g, "mm",
              "smallest distance between " + self_who + " over the saved steps of the cycle" + cap);
  Metric scount = declare("self_penetration_particles_max", g, "1",
                          "largest number of leaflet particles at one saved step " + inside +
                              " to a non-neighbouring particle of their own leaflet");
  Metric cmin =
      declare("chord_separation_min", g, "mm",
              "smallest distance from a chord (straight, papillary tip to anchor) to a "
              "leaflet particle farther than " +
                  mm(exclusion) + " from its anchor, over the saved steps of the cycle" + cap);
  Metric ccount =
      declare("chord_penetration_particles_max", g, "1",
              "largest number of leaflet particles at one saved step " + inside + " to a chord");
  std::vector<Metric> leaflet_set{lmin, lcount, smin, scount}, chord_set{cmin, ccount};
  std::string chord_error;
  if (!run.data.has_field("chordae", "papillary_tip") || !run.data.has_field("chordae", "anchor"))
    chord_error = "results.h5: no body chordae with fields papillary_tip and anchor";

  SeparationParams p{dc, exclusion, 2.0 * dc, frac};
  Extreme leaf, self, chord;
  std::vector<Vec3> x_ref;
  const auto [t0, t1] = run.search_window();
  try {
    VSPH_CHECK(spacing > 0, "no particle spacing in the results, particles.h5 or landmarks");
    run.data.require("leaflets", {"position", "leaflet_id"}, "the penetration check");
    for (size_t k = 0; k < run.data.steps(); ++k) {
      const double t = run.data.times()[k];
      ParticleSet set = run.data.step(k, {"position", "reference_position", "leaflet_id", "flags",
                                          "papillary_tip", "anchor", "stiffness"});
      const Body& b = set.body("leaflets");
      SeparationInput in;
      in.x = vec3s(b.at("position"));
      if (b.has("reference_position"))
        x_ref = vec3s(b.at("reference_position"));
      else if (x_ref.empty())
        x_ref = in.x;  // the first saved step
      VSPH_CHECK(x_ref.size() == in.x.size(),
                 "results.h5: the leaflet particle count changes "
                 "at step "
                     << k);
      in.x_ref = x_ref;
      in.leaflet = ints_or_zero(b, "leaflet_id");
      for (int f : ints_or_zero(b, "flags")) in.fixed.push_back((f & kFlagAnnulus) != 0);
      if (chord_error.empty()) {
        const Body& c = set.body("chordae");
        std::vector<Vec3> tips = vec3s(c.at("papillary_tip"));
        std::vector<int> anchors = ints_or_zero(c, "anchor");
        // a ruptured chord (stiffness 0) is gone; results without stiffness keep every chord
        std::vector<double> K =
            c.has("stiffness") ? reals(c.at("stiffness")) : std::vector<double>(c.count, 1.0);
        for (size_t j = 0; j < c.count; ++j)
          if (K[j] > 0) in.chord_tip.push_back(tips[j]), in.chord_anchor.push_back(anchors[j]);
      }
      Separation s = separation(in, p);
      run.curves.set("leaflet_separation_min", "mm", k, s.leaflets * 1e3);
      run.curves.set("self_separation_min", "mm", k, s.self * 1e3);
      if (chord_error.empty()) run.curves.set("chord_separation_min", "mm", k, s.chords * 1e3);
      if (t < t0 || t > t1) continue;
      leaf.take(s.leaflets, s.leaflets_inside, t);
      self.take(s.self, s.self_inside, t);
      chord.take(s.chords, s.chords_inside, t);
    }
    VSPH_CHECK(leaf.any, "no saved step inside the cycle");
  } catch (const Error& e) {
    run.sheet.fail(leaflet_set, e.what());
    run.sheet.fail(chord_set, e.what());
    return;
  }
  auto at = [](Metric m, json v, double t) {
    m.value = std::move(v);
    m.time = t;
    return m;
  };
  run.sheet.add(at(lmin, leaf.min_distance * 1e3, leaf.min_time));
  run.sheet.add(at(lcount, leaf.most_inside, leaf.most_time));
  run.sheet.add(at(smin, self.min_distance * 1e3, self.min_time));
  run.sheet.add(at(scount, self.most_inside, self.most_time));
  if (!chord_error.empty()) {
    run.sheet.fail(chord_set, chord_error);
    return;
  }
  run.sheet.add(at(cmin, chord.min_distance * 1e3, chord.min_time));
  run.sheet.add(at(ccount, chord.most_inside, chord.most_time));
}

}  // namespace vsph::metrics
