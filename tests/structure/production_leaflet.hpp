// The leaflet sheet and material a shipped mitral case runs with, read from its case.json through
// the stages' own schemas (particles: spacing_mm, smoothing_factor, leaflets.layers and
// thickness_mm; solver.structure: material, artificial viscosity, hourglass control, cfl), so
// a change of a case or of a default moves the tests that use it.
#pragma once
#include <string>

#include "structure_fixtures.hpp"
#include "valvesph/core/config.hpp"
#include "valvesph/particle_gen/schema.hpp"
#include "valvesph/solver/run/scenario.hpp"
#include "valvesph/structure/scenario.hpp"

namespace vsph::structure::testing {

struct ProductionLeaflet {
  SheetLattice sheet;
  MitralOptions options;
  /// A solid model with the case's material, viscosity, hourglass control, cfl and kernel.
  /// Mass scaling is left out: it only scales time, and the tests compare with theory at the
  /// same density.
  SolidModel solid() const {
    SolidModel m;
    m.material = options.material;
    m.viscosity.alpha = options.viscosity_alpha;
    m.hourglass = options.hourglass;
    m.cfl = options.cfl;
    m.kernel = WendlandC2(sheet.h);
    m.configure();
    return m;
  }
};

/// example: a folder name under examples/ (mitral_phantom: 1 mm spacing; mitral_008: 0.5 mm).
inline ProductionLeaflet production_leaflet(const std::string& example) {
  const json c =
      read_json_file(std::string(VALVESPH_SOURCE_DIR) + "/examples/" + example + "/case.json");
  const Config particles =
      pgen::particles_schema()->load(c.value("particles", json()), "particles");
  const Config leaflets = particles.section("leaflets");
  ProductionLeaflet p;
  p.sheet.thickness = leaflets.si("thickness_mm");
  p.sheet.layers = int(leaflets.integer("layers"));
  p.sheet.spacing = particles.si("spacing_mm");
  p.sheet.h = particles.number("smoothing_factor") * p.sheet.spacing;  // particles_stage.cpp
  const Config solver = vsph::solver::solver_schema({{"mitral_structural", declare, run_scenario}})
                            ->load(c.value("solver", json::object()), "solver");
  p.options = options_from_config(solver.section("structure"),
                                  solver.section("time").si("cycle_period"), "open");
  return p;
}

}  // namespace vsph::structure::testing
