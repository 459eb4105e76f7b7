// valvesph-phantom: writes a built-in phantom label map and its landmarks.
//   valvesph-phantom mitral --out DIR [--set annulus_ap_mm=35 ...]
//   valvesph-phantom aorta  --out DIR
#include <CLI/CLI.hpp>
#include <iostream>

#include "valvesph/core/check.hpp"
#include "valvesph/phantom/phantoms.hpp"

int main(int argc, char** argv) {
  using namespace vsph;
  CLI::App app("Writes a built-in phantom (NIfTI label map + landmarks JSON), in LPS mm.",
               "valvesph-phantom");
  std::string kind, out;
  std::vector<std::string> sets;
  app.add_option("kind", kind, "mitral or aorta")->required();
  app.add_option("--out", out, "output folder")->required();
  app.add_option("--set", sets, "override a parameter: name=value (JSON value)");
  app.footer("Mitral parameters:\n" + phantom::mitral_schema()->help("") +
             "\nAorta parameters:\n" + phantom::aorta_schema()->help(""));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "valvesph-phantom: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    VSPH_CHECK(kind == "mitral" || kind == "aorta", "kind: '" << kind << "' is not mitral or aorta");
    json params = json::object();
    for (const auto& s : sets) {
      auto eq = s.find('=');
      VSPH_CHECK(eq != std::string::npos, "--set " << s << ": expected name=value");
      try {
        params[s.substr(0, eq)] = json::parse(s.substr(eq + 1));
      } catch (const json::exception&) {
        VSPH_FAIL("--set " << s << ": value is not a number or JSON value");
      }
    }
    auto schema = kind == "mitral" ? phantom::mitral_schema() : phantom::aorta_schema();
    Config c = schema->load(params, "phantom");
    auto path = phantom::write_phantom(kind, c, out);
    std::cout << "valvesph-phantom: wrote " << path.string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "valvesph-phantom: error: " << vsph::error_text(e) << "\n";
    return 1;
  }
}
