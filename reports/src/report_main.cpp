// valvesph-report: the per-patient report stage (run_stage), or cohort tables with --cohort.
#include <string>

#include "valvesph/reports/cohort.hpp"
#include "valvesph/reports/report_stage.hpp"

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--cohort" || std::string(argv[i]).rfind("--cohort=", 0) == 0)
      return vsph::reports::cohort_main(argc, argv);
  return vsph::run_stage(argc, argv, vsph::reports::report_stage_spec());
}
