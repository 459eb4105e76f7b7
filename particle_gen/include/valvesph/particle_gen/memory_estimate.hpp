// The particles and memory a particles run will need, estimated from the areas and volumes of
// its inputs before anything is allocated, and the refusal when they exceed the memory at hand.
#pragma once
#include <string>

#include "valvesph/core/config.hpp"
#include "valvesph/particle_gen/inputs.hpp"

namespace vsph::pgen {

struct MemoryEstimate {
  double volume_particles = 0;   // fluid and buffers: lumen volume / dp^3
  double surface_particles = 0;  // wall and leaflet layers: area / dp^2 x layers
  double particles() const { return volume_particles + surface_particles; }
  /// Peak bytes of the run (measured per particle kind, see memory_estimate.cpp).
  double bytes() const;
  /// "about 2.1 million particles and 0.8 GB of memory"
  std::string describe() const;
};

/// The estimate for `particles` (the case section) on these inputs and scenario.
MemoryEstimate estimate_memory(const SegmentationInputs& in, const Config& particles,
                               const std::string& scenario);

/// Throws a one-line error naming particles.spacing_mm when the estimate exceeds
/// particles.max_memory_gb, or the available memory where that is not set.
void check_memory(const MemoryEstimate& e, const Config& particles);

}  // namespace vsph::pgen
