// The segmentation stage's outputs as this stage reads them (docs/contracts.md), in SI.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"
#include "valvesph/particle_gen/geometry.hpp"

namespace vsph::pgen {

namespace fs = std::filesystem;

struct Opening {
  std::string name;
  std::string kind;     // "inlet" or "outlet"
  Vec3 centre;          // m
  Vec3 normal;          // unit, out of the lumen
  double area = 0;      // m^2 (0: unknown)
  double diameter = 0;  // m
};

struct Landmarks {
  fs::path file;
  std::string phase;               // "open" or "closed" ("" unknown)
  std::optional<Vec3> valve_axis;  // atrium -> ventricle (mitral), unit
  std::optional<Vec3> annulus_centre;
  std::vector<Vec3> annulus;  // ordered closed ring
  std::vector<Vec3> free_edge_anterior, free_edge_posterior;
  std::optional<Vec3> tip_anterolateral, tip_posteromedial;
  std::optional<Vec3> commissure_anterolateral, commissure_posteromedial;
  std::vector<Opening> openings;
  json raw;  // as read (mm)
};

/// Reads a surface with seg::read_surface, in SI: coordinates times `to_metres` (1e-3 for mm),
/// point field thickness_mm (mm) becomes kThicknessField (m); cell fields ("region",
/// "opening_id") as read.
TriMesh read_structure(const fs::path& path, double to_metres);

/// Reads landmarks.json (mm) into SI; errors name the file and key.
Landmarks read_landmarks(const fs::path& file);

struct SegmentationInputs {
  fs::path dir;
  Landmarks landmarks;
  std::optional<TriMesh> anterior, posterior, lumen;
  std::vector<TriMesh> aortic_leaflets;  // structures/aortic_leaflet_*.vtp, if present
};

/// Reads the structures under <dir>/structures and <dir>/landmarks.json.
SegmentationInputs read_segmentation(const fs::path& dir);

}  // namespace vsph::pgen
