// Synthetic segmentation outputs for the particle-generation tests: an idealised conical mitral
// valve (two leaflet sectors, annulus ring, free edges, papillary tips) and a capped tube lumen.
#pragma once
#include <filesystem>

#include "valvesph/core/config.hpp"
#include "valvesph/particle_gen/geometry.hpp"

namespace vsph::pgen::test {

namespace fs = std::filesystem;

// Mitral: annulus radius R at z = 0, free edge radius r at depth Hz (valve axis +z, atrium to
// ventricle). Anterior spans [-70, 70] deg, posterior [80, 280] deg.
struct MitralGeometry {
  double R = 15e-3, r = 9e-3, Hz = 12e-3;
  double a0 = -70, a1 = 70, p0 = 80, p1 = 280;  // degrees
  int na = 60, ns = 24;                         // grid resolution per leaflet
};

/// Lateral area of a frustum sector [deg0, deg1].
double sector_area(const MitralGeometry& g, double deg0, double deg1);
TriMesh mitral_leaflet(const MitralGeometry& g, double deg0, double deg1, int region0,
                       const std::string& name);
json mitral_landmarks(const MitralGeometry& g, bool with_tips = true);

/// Closed capped cylinder along z from 0 to L (radius R, n around, m along).
TriMesh tube(double R, double L, int n, int m);
json tube_landmarks(double R, double L);

/// A closed thin box sheet of thickness t in y over a w x d rectangle (like the shared leaflets).
TriMesh thin_sheet(double w, double d, double t, int n);

/// Writes <dir>/structures/*.vtp, landmarks.json and an ok manifest.json (segmentation stage).
void write_segmentation(const fs::path& dir, const std::vector<TriMesh>& structures,
                        const json& landmarks);

/// Writes a case file with the given particles section; returns its path.
fs::path write_case(const fs::path& dir, const std::string& scenario, const json& particles);

/// A unique empty temporary folder.
fs::path temp_dir(const std::string& tag);

}  // namespace vsph::pgen::test
