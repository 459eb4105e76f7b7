#include <CLI/CLI.hpp>
#include <iostream>

#include "valvesph/core/check.hpp"
#include "valvesph/reports/cohort.hpp"

namespace vsph::reports {

int cohort_main(int argc, char** argv) {
  CLI::App app("Cohort tables (long, wide, units CSV) and cohort.html over case output folders",
               "valvesph-report --cohort");
  std::string dir, out, mr = "primary";
  app.add_option("--cohort", dir, "folder holding OUT/<case_id>/ case output folders")->required();
  app.add_option("--out", out, "output folder, e.g. OUT/cohort")->required();
  app.add_option("--mitral-regurgitation", mr, "EROA grading: primary or secondary")
      ->check(CLI::IsMember({"primary", "secondary"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "valvesph-report: error: " << e.what() << " (see --cohort --help)\n";
    return 2;
  }
  try {
    fs::path o = fs::absolute(out).lexically_normal();
    auto cases = collect_cohort(dir, o);
    write_cohort(cases, o, mr);
    std::cout << "valvesph-report: cohort of " << cases.size() << " case(s) -> " << o.string()
              << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "valvesph-report: error: " << vsph::error_text(e) << "\n";
    return 1;
  }
}

}  // namespace vsph::reports
