// What the report takes from the solver's results.h5: the step at the metrics stage's peak
// systole, per-particle maximum principal stress of the leaflets and contact, their
// distributions per leaflet and region, and the per-step scalars (flows, pressures).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"
#include "valvesph/reports/svg_plot.hpp"

namespace vsph::reports {

namespace fs = std::filesystem;

struct StepChoice {
  size_t step = 0;
  double time = 0.0;
  std::string how;  // one line: which criterion chose it
};

/// The output step saved at `time_s` (the metrics stage's peak_systole_time); throws if no
/// step lies within 1 ns of it (the metrics ran on other results).
size_t output_step_at(const fs::path& results_h5, double time_s);

struct LeafletState {
  size_t step = 0;
  double time = 0.0;
  std::vector<double> position;      // 3 per particle, m
  std::vector<double> sigma1;        // maximum principal Cauchy stress, Pa
  std::vector<int32_t> leaflet_id;   // -1 when absent
  std::vector<int32_t> region;       // 0 when absent
  std::vector<int32_t> contact;      // empty when the solver wrote no contact field
  json attributes = json::object();  // the step's particle-set attributes
};

/// Reads the leaflets body at step `k`; throws if the file has no leaflets with cauchy_stress.
LeafletState read_leaflets(const fs::path& results_h5, size_t k);

/// The leaflets body of the metrics stage's fields.h5 (peak systole: max_principal_stress,
/// leaflet_id, region, contact_pressure, attribute time); contact where the contact pressure
/// reaches `contact_threshold_pa`. Empty (with `why`) when the file has no such body.
std::optional<LeafletState> leaflets_from_fields(const fs::path& fields_h5,
                                                 double contact_threshold_pa, std::string& why);

/// Box summaries of sigma1 (kPa) per leaflet and per region; `scenario` names the leaflets.
std::vector<Box> stress_by_leaflet(const LeafletState& s, const std::string& scenario);
std::vector<Box> stress_by_region(const LeafletState& s);

/// The JSON "scalars" attribute of every step (empty objects where a step has none).
std::vector<json> step_scalars(const fs::path& results_h5, std::vector<double>* times);

}  // namespace vsph::reports
