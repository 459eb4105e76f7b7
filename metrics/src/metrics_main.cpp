// valvesph-metrics --case CASE.json --in SOLVER_DIR [--in PARTICLES_DIR] [--in SEGMENTATION_DIR]
//                  --out METRICS_DIR
#include "valvesph/core/stage.hpp"
#include "valvesph/metrics/metrics_stage.hpp"

int main(int argc, char** argv) {
  return vsph::run_stage(argc, argv, vsph::metrics::metrics_stage_spec());
}
