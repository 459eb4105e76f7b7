#include "valvesph/particle_gen/schema.hpp"

namespace vsph::pgen {

namespace {

std::shared_ptr<Schema> leaflets_schema() {
  auto s = Schema::make("leaflet particles (mitral and native aortic)");
  s->integer("layers", 3, 1, 15, "particle layers through the thickness (paper: 3)")
      .number("thickness_mm", "mm", 1.0, 0.05, 10, "declared leaflet thickness (paper: 1 mm)")
      .number("anterior_thickness_mm", "mm", 0, 0.05, 10, "anterior leaflet thickness")
      .optional()
      .number("posterior_thickness_mm", "mm", 0, 0.05, 10, "posterior leaflet thickness")
      .optional()
      .string("thickness_source", "declared",
              "declared: thickness_mm (or per leaflet); segmented: point data thickness_mm",
              {"declared", "segmented"})
      .number("density", "kg/m^3", 1100, 100, 1e5, "leaflet tissue density")
      .number("edge_band_mm", "mm", 0, 0.001, 20,
              "particles this close to a border are annulus / free-edge particles (default: "
              "spacing)")
      .optional()
      .integer("relaxation_iterations", 30, 0, 500,
               "Lloyd (centroidal Voronoi) iterations on the mid-surface");
  return s;
}

std::shared_ptr<Schema> chordae_schema() {
  auto s = Schema::make("chordae tendineae springs (eq. 7 of the mitral SPH paper)");
  s->integer("count", 156, 0, 5000, "marginal chords on the free edges (paper: 156)")
      .integer("strut_anterior", 0, 0, 100, "strut chords on the anterior leaflet belly")
      .integer("strut_posterior", 0, 0, 100, "strut chords on the posterior leaflet belly")
      .number("strut_position", "1", 0.5, 0.1, 0.9,
              "strut anchor position from annulus (0) to free edge (1)")
      .number("stiffness", "N/m", 0, 0, 1e7, "spring stiffness K per chord (default: E A / L0)")
      .optional()
      .number("young_modulus", "MPa", 40, 0.01, 1e4,
              "chordal modulus used for K = E A / L0 when stiffness is not given")
      .number("diameter_mm", "mm", 0.5, 0.05, 5, "chord diameter (area for K, particle chains)")
      .number("slack", "1", 1.0, 0.3, 2.0, "slack factor p: force only when L >= p L0")
      .number("rest_length_factor", "1", 1.0, 0.3, 2.0,
              "L0 = factor x anchor-to-tip distance at the segmented phase")
      .boolean("particles", false, "also write each chord as a chain of particles")
      .number("density", "kg/m^3", 1100, 100, 1e5, "chord density (particle chains)");
  return s;
}

std::shared_ptr<Schema> aorta_schema() {
  auto s = Schema::make("aortic lumen: fluid, wall and buffer particles");
  s->integer("wall_layers", 0, 0, 20, "wall particle layers (0: enough for 2h)")
      .integer("buffer_layers", 5, 1, 40, "inlet/outlet buffer depth in spacings (paper: 5)")
      .number("fluid_density", "kg/m^3", 1060, 100, 1e5, "blood density (paper: 1060)")
      .integer("wall_relaxation_iterations", 10, 0, 200,
               "Lloyd iterations for the wall surface distribution")
      .integer("fluid_relaxation_iterations", 40, 0, 1000,
               "most near-wall fluid relaxation steps (0: plain lattice)")
      .number("fluid_relaxation_tolerance", "1", 0.02, 0, 0.5,
              "relaxation stops once every moving fluid particle's kernel sum is within this of "
              "1 (0: run all steps)");
  return s;
}

std::shared_ptr<Schema> native_schema() {
  auto surf = Schema::make("one native aortic leaflet surface");
  surf->string("path", "", "leaflet surface (.stl/.vtp); closed thin sheet or mid-surface")
      .required()
      .string("unit", "mm", "unit of the file's coordinates", {"mm", "cm", "m"});
  auto s = Schema::make("native aortic leaflets");
  s->section_list("surfaces", surf, "leaflet surfaces (empty: segmentation aortic_leaflet_*.vtp)")
      .numbers("source_centre_mm", "mm", {0, 0, 0}, std::nullopt, std::nullopt,
               "valve centre in the surfaces' own frame")
      .numbers("source_axis", "1", {0, 1, 0}, std::nullopt, std::nullopt,
               "flow direction (ventricle to aorta) in the surfaces' own frame")
      .number("scale", "1", 1.0, 0.2, 5.0, "scale applied about source_centre_mm")
      .number("thickness_mm", "mm", 0, 0.05, 10,
              "leaflet thickness (default: measured across each closed sheet)")
      .optional();
  return s;
}

std::shared_ptr<Schema> mechanical_schema() {
  auto s = Schema::make("parametric bileaflet mechanical valve (St. Jude-like)");
  s->number("diameter_mm", "mm", 25, 10, 40, "housing outer diameter (paper: 25 mm)")
      .number("housing_height_mm", "mm", 5, 1, 20, "housing ring axial height")
      .number("housing_thickness_mm", "mm", 1.5, 0.2, 5, "housing ring radial wall")
      .number("leaflet_thickness_mm", "mm", 0.8, 0.1, 3, "leaflet plate thickness")
      .number("hinge_offset", "1", 0.55, 0.1, 0.9,
              "hinge axis distance from the valve centre, fraction of the inner radius")
      .number("clearance_mm", "mm", 0.2, 0, 2, "gap leaflet edge - housing and at the centre")
      .number("closed_angle_deg", "deg", 30, 0, 89, "closed stop, from the valve plane (paper 30)")
      .number("open_angle_deg", "deg", 85, 1, 90, "open stop, from the valve plane (paper 85)")
      .number("initial_angle_deg", "deg", 0, 0, 90, "starting angle (default: closed)")
      .optional()
      .number("density", "kg/m^3", 2000, 100, 2e4, "pyrolytic carbon, about 2 g/cm^3")
      .number("hinge_orientation_deg", "deg", 0, -180, 180,
              "rotation of the hinge axes about the valve axis")
      .integer("layers", 3, 1, 15, "particle layers through leaflet and housing (paper: 3)")
      .boolean("sewing_cuff", true,
               "fill the ring between the housing and the lumen wall with fixed particles");
  return s;
}

std::shared_ptr<Schema> aortic_valve_schema() {
  auto s = Schema::make("valve at the aortic inlet");
  s->string("kind", "none", "none, native (flexible leaflets) or mechanical (rigid bileaflet)",
            {"none", "native", "mechanical"})
      .number("inlet_offset_mm", "mm", 0, 0, 100,
              "valve centre distance into the lumen from the inlet plane (default: buffer "
              "depth + 2h + half the housing)")
      .optional()
      .section("native", native_schema(), "native aortic leaflets")
      .section("mechanical", mechanical_schema(), "mechanical valve");
  return s;
}

}  // namespace

std::shared_ptr<Schema> particles_schema() {
  auto s = Schema::make("particle generation");
  s->number("spacing_mm", "mm", 0.5, 0.01, 20, "particle spacing dp for every body")
      .number("smoothing_factor", "1", 1.4, 1.0, 3.0, "h = factor x dp (paper: 1.4)")
      .number("contact_distance_mm", "mm", 0, 0, 20,
              "bodies at least this far apart at start (default: spacing)")
      .optional()
      .integer("min_particles_across", 4, 1, 1000,
               "fewest particles across an opening or a leaflet before the spacing is too coarse")
      .number("max_memory_gb", "GB", 0, 0.001, 1e5,
              "refuse a run estimated to need more memory (default: the machine's available "
              "memory, MemAvailable)")
      .optional()
      .section("leaflets", leaflets_schema(), "leaflets")
      .section("chordae", chordae_schema(), "chordae tendineae")
      .section("aorta", aorta_schema(), "aortic lumen")
      .section("aortic_valve", aortic_valve_schema(), "valve at the aortic inlet");
  return s;
}

}  // namespace vsph::pgen
