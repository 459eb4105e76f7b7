// valvesph-segment --case CASE.json --out DIR
#include "valvesph/segmentation/segment_stage.hpp"

int main(int argc, char** argv) {
  return vsph::run_stage(argc, argv, vsph::seg::segmentation_stage());
}
