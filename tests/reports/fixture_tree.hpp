// Builds small case output trees (OUT/<case_id>/<stage>/ with manifests) for the report tests:
// a metrics folder from a fixture metrics.json (+ curves.csv), optionally a solver folder with
// a tiny results.h5 (leaflets with stress and contact) and a metrics fields.h5 wall.
#pragma once
#include <filesystem>
#include <string>

namespace vsph::test {

namespace fs = std::filesystem;

struct TreeOptions {
  std::string metrics_fixture;  // file name in tests/reports/fixtures, or an absolute path
  std::string curves_fixture;   // "" for none (same rule)
  bool solver = false;          // write solver/results.h5 (leaflets)
  bool wall_fields = false;     // write metrics/fields.h5 (wall with tawss, osi, ecap)
  bool leaflet_fields = false;  // write metrics/fields.h5 leaflets (stress, contact pressure)
  bool particles = false;       // write particles/particles.h5 (the leaflets' column layout)
  bool lumen = false;           // write segmentation/structures/lumen.vtp (the wall's cylinder)
  // With `solver`: a fluid body in results.h5 (a 12 mm tube, 2 mm grid, axial speed
  // 1.5 (1 - r^2 / R^2) sin(pi k / 4) m/s at step k) and the metrics stage's vena_contracta
  // plane at z = 10 mm.
  bool fluid = false;
  // The metrics stage's cycle (metrics.cycle_start 0, cycle_period): 0 takes the curves'
  // last time (a whole cycle simulated); none without curves.
  double cycle_period = 0;
};

/// The fixtures folder (metrics.json examples; the metrics stage's own when it exists).
fs::path fixtures_dir();

/// Writes OUT/<case_id>/ (case_id from the metrics fixture) and returns it.
fs::path make_case_tree(const fs::path& out, const TreeOptions& o);

/// Writes a case file for the case folder's id and scenario with a `report` section (JSON).
fs::path write_case_file(const fs::path& case_dir, const std::string& report_json);

/// A fresh empty folder under the system temp folder.
fs::path fresh_dir(const std::string& name);

/// Runs a command line, returns its exit status; output goes to `log`.
int run(const std::string& cmd, const fs::path& log);

std::string read_text(const fs::path& p);

/// Removes a test's output folder unless VALVESPH_KEEP_TEST_OUTPUT is set (for inspection).
void remove_output(const fs::path& dir);

}  // namespace vsph::test
