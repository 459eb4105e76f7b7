// valvesph-solve --case CASE.json --in PARTICLES_DIR --out SOLVER_DIR [--resume]
#include "valvesph/core/stage.hpp"
#include "valvesph/solver/run/scenario.hpp"

int main(int argc, char** argv) {
  return vsph::run_stage(argc, argv, vsph::solver::solver_stage(vsph::solver::scenarios()));
}
