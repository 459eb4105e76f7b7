#include "valvesph/reports/solver_data.hpp"

#include <cmath>
#include <map>

#include "valvesph/core/check.hpp"
#include "valvesph/core/h5.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/core/stress.hpp"

namespace vsph::reports {

std::vector<json> step_scalars(const fs::path& results_h5, std::vector<double>* times) {
  ResultsReader r(results_h5);
  if (times) *times = r.times();
  std::vector<json> out;
  for (size_t k = 0; k < r.steps(); ++k) out.push_back(r.scalars(k));
  return out;
}

size_t output_step_at(const fs::path& results_h5, double time_s) {
  ResultsReader r(results_h5);
  const std::vector<double>& t = r.times();
  VSPH_CHECK(!t.empty(), results_h5.string() << ": no output steps");
  size_t k = 0;
  for (size_t j = 1; j < t.size(); ++j)
    if (std::abs(t[j] - time_s) < std::abs(t[k] - time_s)) k = j;
  VSPH_CHECK(std::abs(t[k] - time_s) <= 1e-9,
             results_h5.string() << ": no output step at t = " << time_s << " s (nearest " << t[k]
                                 << " s): the metrics ran on other results");
  return k;
}

LeafletState read_leaflets(const fs::path& results_h5, size_t k) {
  ResultsReader r(results_h5);
  ParticleSet s = r.step(k, {"position", "cauchy_stress", "leaflet_id", "region", "contact"});
  const std::string where = results_h5.string() + ": " + step_group(k);
  VSPH_CHECK(s.has("leaflets"), where << ": no leaflets body");
  const Body& b = s.body("leaflets");
  VSPH_CHECK(b.has("position") && b.has("cauchy_stress"),
             where << "/leaflets: needs position and cauchy_stress");
  LeafletState out;
  out.step = k;
  out.time = r.times()[k];
  out.attributes = s.attributes;
  out.position = b.at("position").real;
  const auto& sig = b.at("cauchy_stress").real;
  for (size_t i = 0; i < b.count; ++i)
    out.sigma1.push_back(max_principal_stress(mat3_row_major(&sig[9 * i])));
  out.leaflet_id =
      b.has("leaflet_id") ? b.at("leaflet_id").ints : std::vector<int32_t>(b.count, -1);
  out.region = b.has("region") ? b.at("region").ints : std::vector<int32_t>(b.count, 0);
  if (b.has("contact")) out.contact = b.at("contact").ints;
  return out;
}

std::optional<LeafletState> leaflets_from_fields(const fs::path& fields_h5, double threshold,
                                                 std::string& why) {
  if (!fs::exists(fields_h5)) return why = "the metrics stage wrote no fields.h5", std::nullopt;
  ParticleSet s;
  try {
    s = read_particles_file(fields_h5);
  } catch (const Error& e) {
    return why = std::string("metrics/fields.h5 is not a particle set (") + e.what() + ")",
           std::nullopt;
  }
  if (!s.has("leaflets")) return why = "metrics/fields.h5 has no leaflets body", std::nullopt;
  const Body& b = s.body("leaflets");
  if (!b.has("position") || !b.has("max_principal_stress"))
    return why = "metrics/fields.h5 leaflets lack position or max_principal_stress", std::nullopt;
  LeafletState out;
  out.time = b.attributes.value("time", 0.0);
  out.attributes = s.attributes;
  out.position = b.at("position").real;
  out.sigma1 = b.at("max_principal_stress").real;
  out.leaflet_id =
      b.has("leaflet_id") ? b.at("leaflet_id").ints : std::vector<int32_t>(b.count, -1);
  out.region = b.has("region") ? b.at("region").ints : std::vector<int32_t>(b.count, 0);
  if (b.has("contact_pressure"))
    for (double p : b.at("contact_pressure").real) out.contact.push_back(p >= threshold ? 1 : 0);
  return out;
}

std::vector<Box> stress_by_leaflet(const LeafletState& s, const std::string& scenario) {
  std::map<int32_t, std::vector<double>> groups;
  for (size_t i = 0; i < s.sigma1.size(); ++i) groups[s.leaflet_id[i]].push_back(s.sigma1[i] / 1e3);
  std::vector<Box> out;
  for (auto& [id, v] : groups) {
    std::string name;
    if (id < 0)
      name = "all leaflets";
    else if (scenario == "mitral_structural")
      name = id == 0 ? "anterior" : id == 1 ? "posterior" : "leaflet " + std::to_string(id);
    else
      name = "cusp " + std::to_string(id + 1);
    out.push_back(summarise(name, std::move(v)));
  }
  return out;
}

std::vector<Box> stress_by_region(const LeafletState& s) {
  std::map<int32_t, std::vector<double>> groups;
  for (size_t i = 0; i < s.sigma1.size(); ++i)
    if (s.region[i] != kRegionNone) groups[s.region[i]].push_back(s.sigma1[i] / 1e3);
  std::vector<Box> out;
  for (auto& [tag, v] : groups) out.push_back(summarise(region_name(tag), std::move(v)));
  return out;
}

}  // namespace vsph::reports
