// valvesph-particles --case CASE.json --in SEGMENTATION_DIR --out PARTICLES_DIR
#include "valvesph/particle_gen/particles_stage.hpp"

int main(int argc, char** argv) {
  return vsph::run_stage(argc, argv, vsph::pgen::particles_stage_spec());
}
