// Chordae tendineae as tension-only springs from a papillary tip to a leaflet anchor particle
// (mitral SPH paper eq. 7).
#pragma once
#include <utility>
#include <vector>

#include "valvesph/structure/solid_body.hpp"

namespace vsph::structure {

struct Chord {
  int32_t anchor = 0;              // leaflet particle index
  int32_t papillary = 0;           // 0 anterolateral, 1 posteromedial
  Vec3 tip_offset = Vec3::Zero();  // attachment point relative to its papillary tip (m)
  double rest_length = 0.0;        // L0 (m), end-diastolic tip-to-anchor distance
  double stiffness = 0.0;          // K (N/m); 0 for a ruptured chord
  double slack = 1.0;              // p: the chord pulls once L >= p L0
  int32_t region = 0;              // RegionTag of the anchor
};

/// Spring force magnitude of eq. 7 for a chord of current length L (>= 0, tension only). A chord
/// pre-tensioned at its rest length (p < 1) takes `pretension` (0..1) of its shortening
/// (onset L0 (1 - (1 - p) pretension)), so it can be loaded together with the pressure.
double chord_tension(const Chord& c, double length, double pretension = 1.0);

/// Where a chord's force acts: leaflet particles and the share of the force each takes (sum 1).
using ChordInsertion = std::vector<std::pair<int32_t, double>>;

/// The leaflet particles within `radius` of the anchor's reference position X[anchor], each
/// weighted by its volume (radius 0: the anchor alone, as in the mitral SPH paper).
ChordInsertion chord_insertion(const SolidBody& body, int32_t anchor, double radius);

/// Sets each share of `in` to its particle's volume over the insertion's total volume.
void weigh_by_volume(ChordInsertion& in, const SolidBody& body);

/// Adds each chord's force (along anchor - tip, its length measured at the anchor) to
/// body.force, spread over insertions[c] when given (else on the anchor); `tips` are the current
/// papillary tips; `tension` (resized) receives each chord's force magnitude (N); `pretension` as
/// in chord_tension.
void add_chordae_forces(SolidBody& body, const std::vector<Chord>& chords,
                        const std::vector<Vec3>& tips, std::vector<double>& tension,
                        const std::vector<ChordInsertion>* insertions = nullptr,
                        double pretension = 1.0);

}  // namespace vsph::structure
