#include "valvesph/segmentation/plausibility.hpp"

#include <cmath>
#include <sstream>

#include "valvesph/core/check.hpp"

namespace vsph::seg {
namespace {

double mm_per(const std::string& unit) {
  return unit == "cm" ? 10.0 : (unit == "m" ? 1000.0 : 1.0);
}

// The advice: the unit among mm, cm, m that puts value nearest typical (log scale) within
// the bounds; for a label map, the factor its spacing is off by.
std::string advice(double v, double lo, double hi, double typical, const LengthOrigin& o) {
  std::ostringstream a;
  if (o.unit.empty()) {
    for (double f : {10.0, 0.1, 1000.0, 0.001})
      if (v * f >= lo && v * f <= hi) {
        a << "its voxel spacing looks " << (f > 1 ? f : 1 / f) << " times too "
          << (f > 1 ? "small" : "large") << " (a header in " << (f > 1 ? "cm or m" : "um")
          << " read as mm?): check the label map's spacing";
        return a.str();
      }
    a << "check the label map's voxel spacing and labels";
    return a.str();
  }
  std::string best;
  double best_d = 1e300;
  for (const char* u : {"mm", "cm", "m"}) {
    if (u == o.unit) continue;
    const double w = v * mm_per(u) / mm_per(o.unit);
    const double d = std::abs(std::log(w / typical));
    if (w >= lo && w <= hi && d < best_d) best_d = d, best = u;
  }
  if (best.empty()) {
    a << "check the surface and its unit (inputs.unit '" << o.unit << "')";
  } else {
    a << "the file looks like " << best << " declared as '" << o.unit << "': set inputs.unit to \""
      << best << "\"";
  }
  return a.str();
}

}  // namespace

void check_anatomical_size(double value_mm, const std::string& what, double lo_mm, double hi_mm,
                           double typical_mm, const LengthOrigin& origin) {
  std::ostringstream v;
  v.precision(3);
  v << value_mm;
  VSPH_CHECK(value_mm >= lo_mm && value_mm <= hi_mm,
             origin.source << ": " << what << " is " << v.str()
                           << " mm, implausible (anatomical range " << lo_mm << "-" << hi_mm
                           << " mm); " << advice(value_mm, lo_mm, hi_mm, typical_mm, origin));
}

void check_aorta_size(const TriMesh& lumen, const LengthOrigin& origin) {
  const auto b = bounds(lumen);
  // Adult and paediatric aortic segments span a few cm to about a metre.
  check_anatomical_size((b.col(1) - b.col(0)).maxCoeff(), "the lumen's extent", 20.0, 1000.0, 100.0,
                        origin);
}

void check_aorta_openings(const std::vector<Opening>& openings, const LengthOrigin& origin) {
  const Opening* big = nullptr;
  for (const auto& o : openings)
    if (!big || o.diameter_mm > big->diameter_mm) big = &o;
  if (!big) return;
  // Adult ascending aorta 21-35 mm, repair advised from 55 mm (Hiratzka et al. 2010, ACCF/AHA
  // thoracic aortic disease guideline, Circulation 121:e266); infant aortic annulus down to
  // about 5 mm (Pettersen et al. 2008, J Am Soc Echocardiogr 21:922). Bounds 3-100 mm: a
  // premature neonate to a giant aneurysm; an adult aorta a factor 10 off either way fails.
  check_anatomical_size(big->diameter_mm,
                        "the aortic lumen's largest opening ('" + big->name + "') diameter", 3.0,
                        100.0, 25.0, origin);
}

void check_mitral_sizes(const json& m, const LengthOrigin& origin) {
  auto value = [&](const char* k) { return m.at(k).at("value").get<double>(); };
  // Normal adult annulus about 29 mm across in diastole (Ormiston et al. 1981, Circulation
  // 64:113); rings 24-40 mm are implanted. Bounds 10-80 mm: infant to severely dilated.
  check_anatomical_size(value("annulus_ap_diameter"), "the mitral annulus AP diameter", 10.0, 80.0,
                        28.0, origin);
  check_anatomical_size(value("annulus_commissural_width"), "the mitral annulus commissural width",
                        10.0, 80.0, 32.0, origin);
  // Adult anterior leaflet about 23 mm, posterior about 14 mm from annulus to free edge
  // (Kunzelman et al. 1994, J Heart Valve Dis 3:491). Bounds 3-60 mm: a factor 10 fails.
  check_anatomical_size(value("anterior_leaflet_length"), "the anterior leaflet length", 3.0, 60.0,
                        23.0, origin);
  check_anatomical_size(value("posterior_leaflet_length"), "the posterior leaflet length", 3.0,
                        60.0, 14.0, origin);
}

}  // namespace vsph::seg
