// THE scenario table of valvesph-solve: one line per scenario.
#include "valvesph/solver/run/scenario.hpp"

namespace vsph::solver {

const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> table{
      {"aortic_fsi", declare_fluid, run_fluid},
      // Leaflet mechanics: replace with {"mitral_structural", <declare "structure">, <run>}.
      {"mitral_structural", nullptr, nullptr},
  };
  return table;
}

}  // namespace vsph::solver
