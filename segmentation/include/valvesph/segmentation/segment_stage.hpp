// The segmentation stage: case sections `inputs` and `segmentation`, and what it writes
// (docs/contracts.md "segmentation/").
#pragma once
#include "valvesph/core/stage.hpp"

namespace vsph::seg {

std::shared_ptr<Schema> inputs_schema();
std::shared_ptr<Schema> segmentation_schema();
/// The files the case names (label map, surface, landmark files), for the skip rule.
std::vector<fs::path> case_input_files(const Case& c, const std::map<std::string, Config>& s);
/// Runs the stage into ctx.out: structures/*.vtp, landmarks.json, measurements.json.
void run_segmentation(StageContext& ctx);
StageSpec segmentation_stage();

}  // namespace vsph::seg
