// The mitral_structural scenario of valvesph-solve: the `structure` subsection of the case's
// solver section, and the run that turns particles.h5 into results.h5 (docs/contracts.md).
#pragma once
#include <memory>

#include "valvesph/core/config.hpp"
#include "valvesph/core/schema_binding.hpp"
#include "valvesph/core/stage.hpp"
#include "valvesph/structure/mitral_model.hpp"

namespace vsph::structure {

/// Declared parameters of solver.structure (lengths mm, pressures mmHg, moduli MPa).
std::shared_ptr<Schema> schema();
/// The same parameters bound to their MitralOptions fields (read by options_from_config).
const Binding<MitralOptions>& options_binding();

/// Model options from a resolved solver.structure section and the cycle length (s,
/// solver.time.cycle_period); `phase` ("open"/"closed") of the segmentation sets the default
/// start of the cycle; CSV paths resolve against `kase`.
MitralOptions options_from_config(const Config& structure, double cycle_period,
                                  const std::string& phase, const Case* kase = nullptr);

/// Runs one mitral_structural simulation from the resolved solver section (structure, time,
/// engine): reads <in_dirs[0]>/particles.h5, writes ctx.out/results.h5 + results.xdmf +
/// checkpoint.h5, fills ctx.summary. Checkpoints every solver.time.checkpoint_interval into
/// ctx.scratch; ctx.resume continues from the last one (bit-identical to an uninterrupted run
/// on the same thread count).
void run(StageContext& ctx, const Config& solver);

/// valvesph-solve's scenario-table hooks: adds "structure" to the solver schema, and runs with
/// the resolved solver.structure section.
void declare(Schema& solver);
void run_scenario(StageContext& ctx);

}  // namespace vsph::structure
