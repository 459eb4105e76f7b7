// The report stage as run by valvesph-report: its case section "report" and its run function.
#pragma once
#include "valvesph/core/stage.hpp"

namespace vsph::reports {

/// Declared parameters of the case section "report".
std::shared_ptr<Schema> report_schema();

/// StageSpec for run_stage: --in takes the metrics folder (required) and optionally the
/// segmentation, particles and solver folders, told apart by their manifests.
StageSpec report_stage_spec();

}  // namespace vsph::reports
