// Planes for flow, pressure drop and EOA placed from the segmentation's centreline or inlet
// opening, so a cohort needs no per-patient plane coordinates (metrics.planes overrides).
#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/metrics/metrics_stage.hpp"

namespace vsph::metrics {
namespace {

const char* kNames[3] = {"lvot", "vena_contracta", "ascending"};
const char* kRoles[3] = {"upstream", "vena_contracta", "downstream"};

// The discs at the declared arc lengths, each interpolated linearly between its two rows.
std::string place_along_centreline(Settings& settings, const Geometry& geometry) {
  const auto& c = geometry.centreline;
  const char* keys[3] = {"lvot_distance_mm", "vena_contracta_distance_mm", "ascending_distance_mm"};
  for (int k = 0; k < 3; ++k) {
    const double s = 1e3 * settings.auto_plane_distances[k];
    VSPH_CHECK(s <= c.back().s_mm,
               "metrics." << keys[k] << ": " << s << " mm lies beyond the end of the centreline ("
                          << c.back().s_mm << " mm long, " << geometry.centreline_file << ")");
    size_t i = 0;
    while (i + 2 < c.size() && c[i + 1].s_mm < s) ++i;
    const double u = (s - c[i].s_mm) / (c[i + 1].s_mm - c[i].s_mm);
    auto mix = [u](const auto& a, const auto& b) { return a + u * (b - a); };
    const Vec3 p = mix(c[i].point, c[i + 1].point), t = mix(c[i].tangent, c[i + 1].tangent);
    const double r = mix(c[i].section_max_radius_mm, c[i + 1].section_max_radius_mm);
    settings.planes.push_back({kNames[k], 1e-3 * p, t.normalized(), 1.1e-3 * r});
    settings.plane_roles.push_back(kRoles[k]);
  }
  return "centreline " + geometry.centreline_file + " from opening " + geometry.centreline_from +
         " (metrics.auto_planes, at arc lengths along it)";
}

}  // namespace

std::string place_auto_planes(Settings& settings, const Geometry& geometry) {
  if (!geometry.centreline.empty()) return place_along_centreline(settings, geometry);
  const json* inlet = nullptr;
  for (const json& o : geometry.openings) {
    if (o.value("kind", "") != "inlet") continue;
    if (o["name"] == "inlet") {
      inlet = &o;
      break;
    }
    if (!inlet || o["radius"].get<double>() > (*inlet)["radius"].get<double>()) inlet = &o;
  }
  if (!inlet) {
    log::warn() << "metrics.auto_planes: no inlet opening in the results, particles or "
                   "segmentation landmarks: no planes placed (declare metrics.planes)";
    return "none: no inlet opening known";
  }
  const Vec3 c((*inlet)["centre"][0].get<double>(), (*inlet)["centre"][1].get<double>(),
               (*inlet)["centre"][2].get<double>());
  // Openings' normals point out of the lumen: the inflow runs against the inlet's.
  const Vec3 n = -Vec3((*inlet)["normal"][0].get<double>(), (*inlet)["normal"][1].get<double>(),
                       (*inlet)["normal"][2].get<double>())
                      .normalized();
  const double r = 1.1 * (*inlet)["radius"].get<double>();
  for (int k = 0; k < 3; ++k) {
    settings.planes.push_back({kNames[k], c + settings.auto_plane_distances[k] * n, n, r});
    settings.plane_roles.push_back(kRoles[k]);
  }
  return "opening " + (*inlet)["name"].get<std::string>() +
         " (metrics.auto_planes, along its inflow axis: no segmentation centreline)";
}

}  // namespace vsph::metrics
