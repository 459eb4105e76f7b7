// The particle-set schema shared by particles.h5, results.h5 and checkpoints.
//
// HDF5 layout of a particle set (under a root group, "/" for particles.h5):
//   <root>/                    attribute "attributes" (JSON text: spacing, smoothing length...)
//   <root>/<body>/             one group per body; attributes "kind" and "attributes" (JSON:
//                              material, units of scalars, per-body parameters)
//   <root>/<body>/<field>      dataset (n) or (n, components); attribute "unit"
// Body names: fluid, wall, leaflets, chordae, mechanical_valve, inlet_buffer, outlet_buffer.
// Body kinds: "fluid", "boundary", "elastic_solid", "rigid_body", "chord".
//
// Standard fields (all SI; a body carries those that apply to it):
//   position            m       3  current position (double)
//   reference_position  m       3  reference configuration (total-Lagrangian solids)
//   velocity            m/s     3
//   volume              m^3     1  represented volume
//   mass                kg      1
//   density             kg/m^3  1
//   pressure            Pa      1
//   normal              1       3  outward unit normal (solids, walls)
//   layer               1       1  int: 0 faces the ventricle (leaflets) / the lumen (walls)
//   leaflet_id          1       1  int: 0 anterior, 1 posterior (mitral); 0..2 aortic cusps
//   region              1       1  int: RegionTag below
//   flags               1       1  int: bitmask of ParticleFlag below
//   opening_id          1       1  int: index of the opening of a buffer particle (-1: none)
//   deformation_gradient 1      9  row-major F (results)
//   cauchy_stress       Pa      9  row-major sigma (results)
//   wss                 Pa      3  wall shear stress vector (results, wall particles)
//   contact             1       1  int: 1 when in contact this step (results)
//   contact_pressure    Pa      1  (results)
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"

namespace vsph {

namespace fs = std::filesystem;

/// Bits of the "flags" field.
enum ParticleFlag : int32_t {
  kFlagFixed = 1,          // held fixed or moved by a prescribed motion (annulus, housing)
  kFlagFreeEdge = 2,       // on a leaflet free edge
  kFlagVentricular = 4,    // on the ventricular surface (pressure load acts here)
  kFlagInletBuffer = 8,    // in an inlet buffer zone
  kFlagOutletBuffer = 16,  // in an outlet buffer zone
  kFlagChordAnchor = 32,   // a chord is attached here
  kFlagAnnulus = 64,       // on the annulus ring
};

/// Values of the "region" field: Carpentier scallops and aortic regions.
enum RegionTag : int32_t {
  kRegionNone = 0,
  kRegionA1 = 1,
  kRegionA2 = 2,
  kRegionA3 = 3,
  kRegionP1 = 4,
  kRegionP2 = 5,
  kRegionP3 = 6,
  kRegionAscending = 10,
  kRegionArch = 11,
  kRegionBranch1 = 12,
  kRegionBranch2 = 13,
  kRegionBranch3 = 14,
  kRegionDescending = 15,
};

/// Name of a region tag ("A1", "P2", "arch", ...), "none" for 0.
std::string region_name(int32_t tag);

/// One named per-particle field: real (double) or integer (int32), n x components values.
struct Field {
  std::string name;
  std::string unit;  // "" or "1" for dimensionless
  int components = 1;
  bool integer = false;
  std::vector<double> real;
  std::vector<int32_t> ints;
  size_t count() const;
};

struct Body {
  std::string name;
  std::string kind;
  json attributes = json::object();
  size_t count = 0;
  std::vector<Field> fields;

  /// Adds a zero-filled field of `count` particles; throws if it already exists.
  Field& add(const std::string& name, int components, const std::string& unit,
             bool integer = false);
  bool has(const std::string& name) const;
  Field& at(const std::string& name);
  const Field& at(const std::string& name) const;
  /// Checks every field holds count x components values.
  void validate() const;
};

struct ParticleSet {
  json attributes = json::object();
  std::vector<Body> bodies;

  Body& add_body(const std::string& name, const std::string& kind, size_t count);
  bool has(const std::string& name) const;
  Body& body(const std::string& name);
  const Body& body(const std::string& name) const;
  size_t total() const;
};

/// Writes the set under group `root` of an open file ("/" writes at the file's root).
void write_particle_set(hid_t file, const std::string& root, const ParticleSet& set);
/// Reads a set written by write_particle_set; `fields` limits which fields are read (empty: all).
ParticleSet read_particle_set(hid_t file, const std::string& root,
                              const std::vector<std::string>& fields = {});

/// The "attributes" JSON object of a particle set's group (an empty object if it has none),
/// without reading the bodies; throws naming `where` if it is not a JSON object.
json read_set_attributes(hid_t group, const std::string& where);

/// Whole-file helpers for particles.h5.
void write_particles_file(const fs::path& path, const ParticleSet& set);
ParticleSet read_particles_file(const fs::path& path);

}  // namespace vsph
