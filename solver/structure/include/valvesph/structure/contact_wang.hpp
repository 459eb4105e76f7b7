// Frictional contact by ideal plastic collision (Wang et al., as in the mitral SPH paper
// eq. 5-6) with average normals after Seo & Min (2006): a particle within the contact distance
// of a non-neighbour particle loses the approaching normal relative velocity, weighted by the
// mass ratio, and up to mu times that tangentially (Coulomb).
#pragma once
#include <vector>

#include "valvesph/structure/solid_body.hpp"

namespace vsph::structure {

struct ContactSettings {
  double distance = 0.0;       // contact distance delta_c (m)
  double friction = 0.05;      // Coulomb coefficient mu (Rim et al. 2014 use 0.05)
  bool between_bodies = true;  // particles of different body_id
  bool self_contact = true;    // same body, not reference neighbours
  int iterations = 3;          // Jacobi sweeps (a particle may touch several others)
  double exclusion = 0.0;      // same bond group closer than this in the reference (2h) are
                               // reference neighbours, never contact partners
  double skin = 0.0;           // Verlet skin of the candidate search (m; with a ContactCache)
  double floor = 0.0;          // fraction of distance: closer pairs are moved apart to it (0: off)
};

/// Kinematic contact partners (chordae particles): position, velocity, effective mass; the
/// impulses they receive come back in `impulse` for their owner to pass on.
struct ContactObstacles {
  std::vector<Vec3> x, v;
  std::vector<double> mass;    // effective mass at the contact point (kg); infinity: rigid
  std::vector<int32_t> group;  // owner id, for excluding partners (e.g. a chord's anchor)
  std::vector<Vec3> impulse;   // out: impulse received this step (N s)
  size_t size() const { return x.size(); }
};

struct ContactStats {
  size_t pairs = 0;          // particle pairs within the contact distance
  size_t active = 0;         // of those, approaching ones that got an impulse
  size_t pushed = 0;         // of those, pairs closer than the floor, moved apart
  double max_impulse = 0.0;  // N s
  double search_seconds = 0.0, impulse_seconds = 0.0;  // wall-clock time of this call's parts
};

/// Candidate pairs within distance + skin of the last neighbour search, reused while no
/// particle (or obstacle) has moved more than half the skin since (a Verlet list): the pairs
/// within the contact distance are then exactly those a fresh search finds, in the same order.
struct ContactCache {
  double skin = 0.0;         // m, the skin of the last search
  std::vector<Vec3> x0, o0;  // body and obstacle positions at the last search
  std::vector<std::pair<int32_t, int32_t>> body, obstacle;  // (i, k > i) and (i, obstacle)
  size_t searches = 0;
  // per-call work arrays kept between calls (no allocation per step)
  struct InRange {
    int32_t i, k;  // k >= 0: body particle; k < 0: obstacle -k-1
    Vec3 n;        // average normal from i towards k
  };
  struct Scratch {
    std::vector<InRange> pairs;  // within the contact distance this step, sorted by (i, k)
    std::vector<int32_t> count, ocount, touched;
    std::vector<Vec3> dv, odv;
    std::vector<std::vector<std::pair<int32_t, int32_t>>> per_particle;  // search candidates
  } scratch;
};

/// Applies the contact impulses to body.v (fixed particles act as infinite mass) for step dt.
/// With s.floor > 0, pairs closer than floor x distance are then moved apart along their line
/// of centres towards it (positions only, mass-weighted, shared among a particle's pairs).
/// Sets `contact` (1 if within delta_c of a partner) and `pressure` (normal force / area0).
/// `obstacle_anchor[k]` (optional) is the particle that obstacle k hangs from: particles
/// within `exclusion` of it in the reference do not touch obstacle k.
ContactStats apply_contact(SolidBody& body, const ContactSettings& s, double dt,
                           std::vector<int32_t>& contact, std::vector<double>& pressure,
                           ContactObstacles* obstacles = nullptr,
                           const std::vector<int32_t>* obstacle_anchor = nullptr,
                           ContactCache* cache = nullptr);

}  // namespace vsph::structure
