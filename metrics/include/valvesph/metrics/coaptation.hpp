// Leaflet coaptation at one instant (Rim et al. 2014, BioMed Eng OnLine 13:31): contact region
// from contact pressure above a threshold (or the solver's contact flags), coapted and
// non-coapted free-edge length, and the largest gap between the leaflets along the free edge.
#pragma once
#include <vector>

#include "valvesph/metrics/stress.hpp"

namespace vsph::metrics {

/// Leaflet particles at one step (all vectors of one length; layer all 0 when absent).
struct LeafletSnapshot {
  std::vector<Vec3> x;      // current positions
  std::vector<Vec3> x_ref;  // reference positions (free-edge ordering), or current
  std::vector<int> leaflet, region, flags, layer;
  std::vector<double> volume;
  std::vector<char> contact;  // 1 where the particle is in contact
};

struct CoaptationParams {
  double spacing = 0;            // m, particle spacing (a particle's size across the sheet)
  double coaptation_radius = 0;  // m: a free-edge particle is coapted with contact this close
  double contact_distance = 0;   // m, centre distance of two touching sheets
};

struct CoaptationResult {
  double contact_area = 0;      // m^2, anterior mid-surface area in contact
  double height = 0;            // m, extent of the contact region along the valve axis
  double coapted_length = 0;    // m, free-edge length coapted (mean of the two leaflets)
  double uncoapted_length = 0;  // m, free-edge length not coapted (mean of the two leaflets)
  double uncoapted_per_leaflet[2] = {0, 0};  // m, anterior (0) and posterior (1)
  double max_gap = 0;                        // m
  size_t contact_count = 0;
  size_t free_edge_count = 0;
};

/// Coaptation measures; `axis` is the valve axis, `centre` the annulus centre (free-edge
/// particles are chained by their angle about it). Throws if there is no free-edge particle.
CoaptationResult coaptation(const LeafletSnapshot& s, const Vec3& axis, const Vec3& centre,
                            const CoaptationParams& p);

}  // namespace vsph::metrics
