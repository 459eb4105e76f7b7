// Leaflet interpenetration check at one instant: how close the leaflet particles come to the
// other leaflet, to non-neighbouring parts of their own leaflet and to the chords, measured
// against the contact distance the solver keeps between touching solids.
#pragma once
#include <limits>
#include <vector>

#include "valvesph/metrics/stress.hpp"

namespace vsph::metrics {

struct SeparationInput {
  std::vector<Vec3> x;       // current leaflet particle positions
  std::vector<Vec3> x_ref;   // reference positions (who is a neighbour), same length
  std::vector<int> leaflet;  // leaflet id per particle
  std::vector<char> fixed;   // 1: prescribed (annulus): skipped in pairs of leaflets. May be empty
  std::vector<Vec3> chord_tip;    // papillary end of each chord present
  std::vector<int> chord_anchor;  // its anchor particle (index into x)
};

struct SeparationParams {
  double contact_distance = 0;   // m, centre distance of two touching solids (> 0)
  double exclusion = 0;          // m: closer than this in the reference = neighbours, skipped
  double search = 0;             // m, largest distance looked for (>= contact_distance)
  double inside_fraction = 0.5;  // a particle closer than this x contact_distance is inside
};

/// Smallest distances (m; `search` when nothing comes closer) and the number of leaflet
/// particles "inside" (closer than inside_fraction x contact_distance to a partner).
struct Separation {
  double leaflets = 0;  // between particles of different leaflets, neither of them fixed
  double self =
      0;  // between particles of one leaflet farther than exclusion apart in the reference
  double chords = 0;  // from a chord's straight tip-anchor segment to a leaflet particle
                      // farther than exclusion from the anchor in the reference
  size_t leaflets_inside = 0, self_inside = 0, chords_inside = 0;
};

/// Throws on inconsistent lengths, a bad anchor index or non-positive distances.
Separation separation(const SeparationInput& in, const SeparationParams& p);

/// Distance from point q to the segment a-b.
double point_segment_distance(const Vec3& q, const Vec3& a, const Vec3& b);

}  // namespace vsph::metrics
