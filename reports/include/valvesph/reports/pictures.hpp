// Pictures rendered with VTK by the separate `valvesph-render` program (the only part that
// links VTK's rendering): point data go out as legacy VTK files with a JSON job, PNGs come
// back. Without a display the renderer runs under xvfb-run. A picture that cannot be rendered
// carries the reason instead of an image.
#pragma once
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"
#include "valvesph/reports/leaflet_surface.hpp"

namespace vsph::reports {

namespace fs = std::filesystem;

struct PictureSpec {
  std::string name;                           // file stem, [a-z0-9_]
  std::string title;                          // drawn into the picture
  std::string caption;                        // below it in the report
  std::string scalar_title;                   // colour bar title, e.g. "max principal stress [kPa]"
  std::vector<double> points_mm;              // 3 per point
  std::vector<double> scalars;                // one per point, in the colour bar's unit
  bool categorical = false;                   // 0/1 values: grey / red, no colour bar
  std::array<double, 2> range{0, 0};          // colour range (lo == hi: the data range)
  std::array<double, 3> direction{0, -1, 0};  // from the focal point to the camera
  std::array<double, 3> up{0, 0, 1};
  // Leaflet surfaces instead of points: triangulated by the renderer in each part's chart,
  // triangles with a reference edge over max_edge_mm dropped, coloured by interpolated value.
  std::vector<SheetPart> sheets;
  double max_edge_mm = 0;
  // A surface (VTK XML PolyData in mm) coloured by the points' scalars interpolated onto it
  // (Gaussian kernel of this radius); empty: the points themselves are drawn.
  fs::path surface_vtp;
  double surface_radius_mm = 0;
};

struct Picture {
  std::string name, title, caption;
  std::string png;    // the PNG bytes; empty when not rendered
  std::string error;  // why not rendered
};

/// A named camera direction for fixed anatomical views.
struct View {
  std::string name;
  std::array<double, 3> direction, up;
};

/// Fixed views: mitral atrial (surgical) and side views about the valve axis; aortic anterior
/// and left lateral (LPS). Without a valve axis the mitral views fall back to LPS directions.
std::vector<View> anatomical_views(const std::string& scenario,
                                   const std::optional<std::array<double, 3>>& valve_axis);

/// Renders every spec with `renderer` (path of valvesph-render) in `work_dir`.
std::vector<Picture> render_pictures(const std::vector<PictureSpec>& specs,
                                     const fs::path& renderer, const fs::path& work_dir,
                                     int width = 800, int height = 600, int timeout_s = 120);

/// Writes points and scalars as a legacy ASCII VTK polydata file (vertices).
void write_legacy_points(const fs::path& file, const std::vector<double>& points,
                         const std::vector<double>& scalars);

/// Writes a sheet part: POINTS are its chart (u, v, 0); point data value, deformed, reference.
void write_legacy_sheet(const fs::path& file, const SheetPart& part);

/// The q-th quantile (0..1) of the finite values (NaN when none).
double quantile(std::vector<double> v, double q);

}  // namespace vsph::reports
