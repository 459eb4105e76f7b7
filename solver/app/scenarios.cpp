// THE scenario table of valvesph-solve: one line per scenario.
#include "valvesph/solver/run/scenario.hpp"
#include "valvesph/structure/scenario.hpp"

namespace vsph::solver {

const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> table{
      {"aortic_fsi", declare_fluid, run_fluid},
      {"mitral_structural", structure::declare, structure::run_scenario},
  };
  return table;
}

}  // namespace vsph::solver
