#include "valvesph/structure/chordae_springs.hpp"

#include "valvesph/core/check.hpp"

namespace vsph::structure {

double chord_tension(const Chord& c, double length, double pretension) {
  // Mitral SPH paper eq. (7): f_s = (L - p L0) K if L >= p L0, else 0
  const double p = c.slack < 1.0 ? 1.0 - (1.0 - c.slack) * pretension : c.slack;
  const double onset = p * c.rest_length;
  return length >= onset ? (length - onset) * c.stiffness : 0.0;
}

ChordInsertion chord_insertion(const SolidBody& body, int32_t anchor, double radius) {
  VSPH_CHECK(anchor >= 0 && size_t(anchor) < body.size(),
             "chord insertion: anchor " << anchor << " is not a leaflet particle");
  if (radius <= 0.0) return {{anchor, 1.0}};
  ChordInsertion in;
  for (size_t j = 0; j < body.size(); ++j)
    if ((body.X[j] - body.X[anchor]).norm() <= radius) in.push_back({int32_t(j), 0.0});
  weigh_by_volume(in, body);
  return in;
}

void weigh_by_volume(ChordInsertion& in, const SolidBody& body) {
  double vsum = 0.0;
  for (const auto& [j, w] : in) vsum += body.volume[j];
  for (auto& [j, w] : in) w = body.volume[j] / vsum;
}

void add_chordae_forces(SolidBody& body, const std::vector<Chord>& chords,
                        const std::vector<Vec3>& tips, std::vector<double>& tension,
                        const std::vector<ChordInsertion>* insertions, double pretension) {
  tension.assign(chords.size(), 0.0);
  for (size_t c = 0; c < chords.size(); ++c) {
    const Chord& ch = chords[c];
    VSPH_CHECK(ch.anchor >= 0 && size_t(ch.anchor) < body.size(),
               "chord " << c << ": anchor " << ch.anchor << " is not a leaflet particle");
    VSPH_CHECK(ch.papillary >= 0 && size_t(ch.papillary) < tips.size(),
               "chord " << c << ": papillary id " << ch.papillary << " unknown");
    const Vec3 d = body.x[ch.anchor] - (tips[ch.papillary] + ch.tip_offset);
    const double L = d.norm();
    const double f = chord_tension(ch, L, pretension);
    tension[c] = f;
    if (!(f > 0.0)) continue;
    if (!insertions) {
      body.force[ch.anchor] -= f * d / L;
      continue;
    }
    for (const auto& [j, w] : (*insertions)[c]) body.force[j] -= w * f * d / L;
  }
}

}  // namespace vsph::structure
