// A synthetic open mitral valve in the particles.h5 layout (docs/contracts.md), for tests that
// must not wait for the segmentation and particle stages: two leaflets on a cone hanging from a
// circular annulus (radius R, plane z = 0, valve axis +z towards the ventricle), three particle
// layers, two annulus rows fixed, the outer layer (facing the ventricle wall) loaded, chords from
// two papillary tips to the free-edge particles of the middle layer.
#pragma once
#include <cmath>
#include <numbers>

#include "valvesph/core/particles.hpp"

namespace vsph::structure::testing {

struct SyntheticValve {
  double R = 10e-3, length = 8e-3, tilt_deg = 20.0, dp = 0.5e-3, rho = 1100.0;
  double tip_depth = 20e-3, tip_radius = 5e-3, chord_stiffness = 20.0, slack = 1.0;
  double half_span_deg = 75.0;  // each leaflet covers +-75 deg about its centre (gap 30 deg)
};

inline ParticleSet make_synthetic_valve(const SyntheticValve& v) {
  using std::cos, std::sin;
  const double pi = std::numbers::pi, th = v.tilt_deg * pi / 180.0;
  struct P {
    double x, y, z, nx, ny, nz;
    int layer, leaflet, region, flags;
  };
  std::vector<P> ps;
  std::vector<size_t> edge;  // middle-layer free-edge particles
  const int ns = int(std::lround(v.length / v.dp));
  for (int leaflet = 0; leaflet < 2; ++leaflet) {
    const double c = leaflet == 0 ? 0.0 : pi;  // anterior centred at +x, posterior at -x
    const double span = v.half_span_deg * pi / 180.0;
    for (int is = 0; is <= ns; ++is) {
      const double s = is * v.dp;
      const double r = v.R - s * sin(th), z = s * cos(th);
      const int nphi = std::max(2, int(std::lround(2 * span * r / v.dp)));
      for (int ip = 0; ip <= nphi; ++ip) {
        const double phi = c - span + 2 * span * ip / nphi;
        const double er[3] = {cos(phi), sin(phi), 0.0};
        const double n[3] = {cos(th) * er[0], cos(th) * er[1], sin(th)};  // out of the cone
        for (int layer = 0; layer < 3; ++layer) {
          const double off = (1 - layer) * v.dp;  // layer 0 outermost: faces the ventricle
          P p{r * er[0] + off * n[0],
              r * er[1] + off * n[1],
              z + off * n[2],
              n[0],
              n[1],
              n[2],
              layer,
              leaflet,
              0,
              0};
          const int third = std::min(2, int(3.0 * ip / (nphi + 1)));
          p.region = (leaflet == 0 ? kRegionA1 : kRegionP1) + third;
          if (is <= 1) p.flags |= kFlagFixed | kFlagAnnulus;
          if (is == ns) p.flags |= kFlagFreeEdge;
          if (layer == 0) p.flags |= kFlagVentricular;
          if (is == ns && layer == 1 && ip % 2 == 0) {
            p.flags |= kFlagChordAnchor;
            edge.push_back(ps.size());
          }
          ps.push_back(p);
        }
      }
    }
  }
  ParticleSet set;
  const double V = v.dp * v.dp * v.dp;
  Body& L = set.add_body("leaflets", "elastic_solid", ps.size());
  L.add("position", 3, "m");
  L.add("reference_position", 3, "m");
  L.add("volume", 1, "m^3");
  L.add("mass", 1, "kg");
  L.add("normal", 3, "1");
  L.add("layer", 1, "1", true);
  L.add("leaflet_id", 1, "1", true);
  L.add("region", 1, "1", true);
  L.add("flags", 1, "1", true);
  Field& x = L.at("position");
  Field& X = L.at("reference_position");
  Field& vol = L.at("volume");
  Field& m = L.at("mass");
  Field& nn = L.at("normal");
  Field& lay = L.at("layer");
  Field& lid = L.at("leaflet_id");
  Field& reg = L.at("region");
  Field& fl = L.at("flags");
  for (size_t i = 0; i < ps.size(); ++i) {
    const double pos[3] = {ps[i].x, ps[i].y, ps[i].z}, nor[3] = {ps[i].nx, ps[i].ny, ps[i].nz};
    for (int a = 0; a < 3; ++a) {
      x.real[3 * i + a] = X.real[3 * i + a] = pos[a];
      nn.real[3 * i + a] = nor[a];
    }
    vol.real[i] = V;
    m.real[i] = v.rho * V;
    lay.ints[i] = ps[i].layer;
    lid.ints[i] = ps[i].leaflet;
    reg.ints[i] = ps[i].region;
    fl.ints[i] = ps[i].flags;
  }
  // papillary tips under the commissures (+y anterolateral, -y posteromedial)
  const double tips[2][3] = {{0.0, v.tip_radius, v.tip_depth}, {0.0, -v.tip_radius, v.tip_depth}};
  Body& C = set.add_body("chordae", "chord", edge.size());
  C.add("papillary_tip", 3, "m");
  C.add("papillary_id", 1, "1", true);
  C.add("anchor", 1, "1", true);
  C.add("rest_length", 1, "m");
  C.add("stiffness", 1, "N/m");
  C.add("slack", 1, "1");
  C.add("region", 1, "1", true);
  Field& tip = C.at("papillary_tip");
  Field& pid = C.at("papillary_id");
  Field& anc = C.at("anchor");
  Field& L0 = C.at("rest_length");
  Field& K = C.at("stiffness");
  Field& sl = C.at("slack");
  Field& cr = C.at("region");
  for (size_t c = 0; c < edge.size(); ++c) {
    const P& a = ps[edge[c]];
    const int p = a.y >= 0 ? 0 : 1;
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      tip.real[3 * c + k] = tips[p][k];
      const double d = (k == 0 ? a.x : k == 1 ? a.y : a.z) - tips[p][k];
      d2 += d * d;
    }
    pid.ints[c] = p;
    anc.ints[c] = int32_t(edge[c]);
    L0.real[c] = std::sqrt(d2);
    K.real[c] = v.chord_stiffness;
    sl.real[c] = v.slack;
    cr.ints[c] = a.region;
  }
  set.attributes = {{"spacing", v.dp},
                    {"smoothing_length", 1.3 * v.dp},
                    {"valve_axis", {0.0, 0.0, 1.0}},
                    {"annulus_centre", {0.0, 0.0, 0.0}},
                    {"phase", "open"},
                    {"papillary_tips",
                     {{tips[0][0], tips[0][1], tips[0][2]}, {tips[1][0], tips[1][1], tips[1][2]}}}};
  return set;
}

}  // namespace vsph::structure::testing
