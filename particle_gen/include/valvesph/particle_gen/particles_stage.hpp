// The particles stage: segmentation folder -> particles.h5 + particles.xdmf (valvesph-particles).
#pragma once
#include "valvesph/core/particles.hpp"
#include "valvesph/core/stage.hpp"
#include "valvesph/particle_gen/inputs.hpp"

namespace vsph::pgen {

/// Builds every body for the case's scenario; fills `summary` with the stage's figures.
/// `case_dir` resolves relative surface paths in the case section.
ParticleSet generate_particles(const SegmentationInputs& in, const Config& cfg,
                               const std::string& scenario, const Case* kase, json& summary);

StageSpec particles_stage_spec();

}  // namespace vsph::pgen
