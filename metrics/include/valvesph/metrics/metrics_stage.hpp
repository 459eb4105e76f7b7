// valvesph-metrics: solver results -> metrics.json, curves.csv, fields.h5 + fields.xdmf.
// A metric whose inputs are missing (a field, a plane that cuts no fluid, a cycle longer than
// the simulated time) is listed as not_computed with the reason; the stage fails only when
// no metric at all could be computed, or when results.h5 or the case itself is unusable.
#pragma once
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/centreline.hpp"
#include "valvesph/core/config.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/core/stage.hpp"
#include "valvesph/metrics/curves.hpp"
#include "valvesph/metrics/line_probe.hpp"
#include "valvesph/metrics/metric_sheet.hpp"
#include "valvesph/metrics/plane_flux.hpp"
#include "valvesph/metrics/step_data.hpp"

namespace vsph::metrics {

/// Declared parameters of the case section "metrics".
std::shared_ptr<Schema> metrics_schema();

/// The resolved settings (SI).
struct Settings {
  double cycle_start = 0, cycle_period = 0.8;
  std::optional<double> peak_systole_time;
  double contact_threshold = 50e3;
  double coaptation_radius = 1e-3;
  std::optional<double> contact_distance;  // default: the particles stage's, else spacing
  double footprint_factor = 0.71;
  std::optional<double> raster_cell;  // default: spacing / 4
  double closed_fraction = 0.05;
  double leaflet_open_fraction = 0.05;  // mechanical leaflet open above this share of its span
  std::optional<double> neighbour_exclusion;  // default: 3 spacings
  double penetration_fraction = 0.5;
  double slab_factor = 2.0;  // slab thickness in particle spacings
  double opening_offset = 3e-3;
  double tawss_low = 0.4, tawss_high = 2.5, ecap_high = 1.38;
  double gorlin_constant = 44.3;
  std::vector<Plane> planes;
  std::vector<std::string> plane_roles;  // flow, upstream, downstream, vena_contracta
  std::optional<Plane> valve_plane;
  std::vector<Line> lines;         // metrics.lines: sampled into lines.csv
  std::optional<Vec3> valve_axis;  // declared (atrium/ventricle to aorta direction)
  bool auto_planes = true;         // place planes from the inlet when none are declared
  std::array<double, 3> auto_plane_distances{8e-3, 20e-3, 35e-3};  // lvot, vc, ascending
  static Settings from(const Config& c, const std::string& scenario);
};

/// Geometry known from the results or the earlier stages' files (SI).
struct Geometry {
  double spacing = 0;
  double smoothing_length = 0;     // the kernel's h (0: unknown)
  double contact_distance = 0;     // touching distance of two solids (0: unknown)
  std::optional<Vec3> valve_axis;  // atrium -> ventricle (mitral), ventricle -> aorta
  std::optional<Vec3> annulus_centre;
  json openings = json::array();          // [{name, kind, centre, normal, radius}] SI
  std::vector<CentrelineRow> centreline;  // the segmentation's centreline.csv (mm), if any
  std::string centreline_file, centreline_from;
  std::optional<Plane> housing;  // the mechanical valve's housing disc (body attributes)
  json mechanical_valve;         // the mechanical_valve body's attributes (null: none)
  /// The valve plane: metrics.valve_plane when declared, else the housing disc (nullopt: none).
  std::optional<Plane> valve_plane(const Settings& s) const {
    return s.valve_plane ? s.valve_plane : housing;
  }
};

/// Everything a metrics module needs.
struct Run {
  const ResultsData& data;
  const Settings& settings;
  const Geometry& geometry;
  std::string scenario;
  MetricSheet& sheet;
  Curves& curves;
  ParticleSet& fields;                             // per-particle output fields (fields.h5)
  std::optional<std::pair<double, double>> cycle;  // the cycle when inside the simulated time
  std::string cycle_error;                         // why not, otherwise
  std::optional<size_t> peak_step;
  /// Flow rate (m^3/s) per saved step through each plane that could be sampled, by plane name
  /// (openings, declared planes and "valve"); filled by flow_metrics.
  std::map<std::string, std::vector<double>> plane_flow;
  /// The cycle window or a throw naming why there is none.
  std::pair<double, double> require_cycle() const;
  /// The steps to search for maxima: the cycle when valid, else every step.
  std::pair<double, double> search_window() const;
};

/// metrics.auto_planes: lvot (upstream), vena_contracta and ascending (downstream) discs at
/// settings.auto_plane_distances, added to settings.planes. Along the segmentation's
/// centreline where it is known (arc length from the inlet; normal its tangent, radius 1.1 x
/// its section's farthest wall point), else on the inlet opening's straight axis (radius 1.1 x
/// the inlet's; the inlet is the opening named "inlet", else the widest of kind inlet).
/// Returns what they were placed from (for the manifest), or why none were (no inlet known);
/// throws when a distance lies beyond the centreline's end.
std::string place_auto_planes(Settings& settings, const Geometry& geometry);

void peak_systole_metrics(Run& run);
/// metrics.lines -> `file` (lines.csv); `summary` gets each line's samples, steps and window.
void line_metrics(const Run& run, const std::filesystem::path& file, json& summary);
void orifice_metrics(Run& run);
void leaflet_stress_metrics(Run& run);
void coaptation_metrics(Run& run);
void separation_metrics(Run& run);
void flow_metrics(Run& run);
/// Mechanical leaflet angles (opening, fully open, closing times) and the valve plane's
/// forward, regurgitant, closing and leakage volumes; after flow_metrics.
void valve_cycle_metrics(Run& run);
void wall_shear_metrics(Run& run);

/// Geometry from the results attributes, then the --in particles / segmentation folders.
Geometry load_geometry(const ResultsData& data, const std::vector<std::filesystem::path>& in_dirs);

/// Runs every metric into ctx.out; throws if none could be computed.
void run_metrics(StageContext& ctx);

StageSpec metrics_stage_spec();

}  // namespace vsph::metrics
