// Chordae tendineae as springs from papillary tips to leaflet anchors (eq. 7 of the mitral SPH
// paper: f = K (L - p L0) when L >= p L0), optionally also as chains of particles.
#pragma once
#include <optional>
#include <vector>

#include "valvesph/core/particles.hpp"
#include "valvesph/particle_gen/leaflets.hpp"

namespace vsph::pgen {

struct ChordOptions {
  int count = 156;         // marginal chords over all free edges
  int strut_anterior = 0;  // strut chords on leaflet 0's belly
  int strut_posterior = 0;
  double strut_position = 0.5;
  std::optional<double> stiffness;  // N/m; else E A / L0
  double young_modulus = 40e6;
  double diameter = 0.5e-3;
  double slack = 1.0;
  double rest_length_factor = 1.0;
  bool particles = false;
  double density = 1100;
  double contact_distance = 0;  // chain particles keep this far from the leaflets
  Vec3 axis = Vec3::UnitZ();    // valve axis (atrium -> ventricle)
  Vec3 tips[2];                 // 0 anterolateral, 1 posteromedial
};

struct Chordae {
  Body springs;                 // "chordae", kind "chord"
  std::optional<Body> chain;    // "chordae_particles", kind "chord_particles"
  std::vector<size_t> anchors;  // leaflet particle indices (for the anchor flag)
};

/// `sets` and `offsets` as given to leaflets_body (leaflet 0 anterior, 1 posterior).
Chordae build_chordae(const std::vector<LeafletSet>& sets, const std::vector<size_t>& offsets,
                      const std::vector<Vec3>& leaflet_positions, const ChordOptions& opt);

}  // namespace vsph::pgen
