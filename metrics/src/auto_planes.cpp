// Planes for flow, pressure drop and EOA placed from the segmentation's inlet opening, so a
// cohort needs no per-patient plane coordinates (metrics.planes stays an override).
#include "valvesph/core/log.hpp"
#include "valvesph/metrics/metrics_stage.hpp"

namespace vsph::metrics {

std::string place_planes_from_inlet(Settings& settings, const Geometry& geometry) {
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
  const char* names[3] = {"lvot", "vena_contracta", "ascending"};
  const char* roles[3] = {"upstream", "vena_contracta", "downstream"};
  for (int k = 0; k < 3; ++k) {
    settings.planes.push_back({names[k], c + settings.auto_plane_distances[k] * n, n, r});
    settings.plane_roles.push_back(roles[k]);
  }
  return "opening " + (*inlet)["name"].get<std::string>() +
         " (metrics.auto_planes, along its inflow axis)";
}

}  // namespace vsph::metrics
