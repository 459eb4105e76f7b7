#include "valvesph/metrics/coaptation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "valvesph/core/check.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/metrics/orifice.hpp"

namespace vsph::metrics {

namespace {

// Free-edge particles of one leaflet (outer layer only) chained by angle about the centre;
// the chain starts after the largest angular gap, so an edge crossing +-pi stays in one piece.
std::vector<size_t> free_edge_chain(const LeafletSnapshot& s, int leaflet, const PlaneFrame& f) {
  std::vector<std::pair<double, size_t>> a;
  for (size_t i = 0; i < s.x.size(); ++i)
    if (s.leaflet[i] == leaflet && (s.flags[i] & kFlagFreeEdge) && s.layer[i] == 0) {
      Eigen::Vector2d q = f.project(s.x_ref[i]);
      a.emplace_back(std::atan2(q.y(), q.x()), i);
    }
  std::sort(a.begin(), a.end());
  if (a.size() < 2) {
    std::vector<size_t> one;
    for (auto& [ang, i] : a) one.push_back(i);
    return one;
  }
  size_t start = 0;
  double widest = a.front().first + 2 * M_PI - a.back().first;
  for (size_t k = 1; k < a.size(); ++k)
    if (a[k].first - a[k - 1].first > widest) {
      widest = a[k].first - a[k - 1].first;
      start = k;
    }
  std::vector<size_t> chain;
  for (size_t k = 0; k < a.size(); ++k) chain.push_back(a[(start + k) % a.size()].second);
  return chain;
}

}  // namespace

CoaptationResult coaptation(const LeafletSnapshot& s, const Vec3& axis, const Vec3& centre,
                            const CoaptationParams& p) {
  const size_t n = s.x.size();
  CoaptationResult r;
  std::vector<size_t> contact;
  int layers[2] = {1, 1};
  for (size_t i = 0; i < n; ++i) {
    if (s.leaflet[i] == 0 || s.leaflet[i] == 1)
      layers[s.leaflet[i]] = std::max(layers[s.leaflet[i]], s.layer[i] + 1);
    if (s.contact[i]) contact.push_back(i);
  }
  r.contact_count = contact.size();
  // Contact area on the anterior leaflet: each particle stands for V / (layers * spacing) of
  // mid-surface (the paper reads contact pressure on the anterior leaflet, Rim et al. 2014).
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i : contact) {
    if (s.leaflet[i] == 0) r.contact_area += s.volume[i] / (layers[0] * p.spacing);
    double h = s.x[i].dot(axis);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  // Coaptation height: extent of the contact region along the valve axis (centres + one size).
  if (!contact.empty()) r.height = hi - lo + p.spacing;

  PlaneFrame f = PlaneFrame::make(centre, axis);
  double coapted[2] = {0, 0}, open[2] = {0, 0};
  for (int lf = 0; lf < 2; ++lf) {
    std::vector<size_t> chain = free_edge_chain(s, lf, f);
    r.free_edge_count += chain.size();
    std::vector<char> ok(chain.size(), 0);
    for (size_t k = 0; k < chain.size(); ++k) {
      const Vec3& q = s.x[chain[k]];
      for (size_t i : contact)
        if ((s.x[i] - q).norm() <= p.coaptation_radius) {
          ok[k] = 1;
          break;
        }
      if (ok[k]) continue;
      // Gap: distance to the nearest particle of the other leaflet, less the touching distance.
      double d = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < n; ++i)
        if (s.leaflet[i] == 1 - lf) d = std::min(d, (s.x[i] - q).norm());
      if (std::isfinite(d)) r.max_gap = std::max(r.max_gap, std::max(0.0, d - p.contact_distance));
    }
    // Each chain segment counts as coapted, open, or half each when its ends differ.
    for (size_t k = 0; k + 1 < chain.size(); ++k) {
      double len = (s.x[chain[k + 1]] - s.x[chain[k]]).norm();
      double w = 0.5 * (ok[k] + ok[k + 1]);
      coapted[lf] += w * len;
      open[lf] += (1.0 - w) * len;
    }
  }
  VSPH_CHECK(r.free_edge_count > 0, "no leaflet particle carries the free-edge flag");
  r.uncoapted_per_leaflet[0] = open[0];
  r.uncoapted_per_leaflet[1] = open[1];
  r.coapted_length = 0.5 * (coapted[0] + coapted[1]);
  r.uncoapted_length = 0.5 * (open[0] + open[1]);
  return r;
}

}  // namespace vsph::metrics
