// Idealised aortic root, arch, three supra-aortic branches and descending aorta, in LPS mm:
// ascending aorta up (+z) from the inlet, the arch turning posteriorly (+y) over the top, the
// descending aorta down. One inlet (aortic root) and four outlets (three branches, descending).
#include <cmath>
#include <numbers>

#include "valvesph/core/check.hpp"
#include "valvesph/phantom/phantoms.hpp"

namespace vsph::phantom {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

/// A tube: polyline centreline with a radius per node; its open end(s) are cut flat.
struct Tube {
  std::vector<Vector3d> c;
  std::vector<double> r;
  bool flat_start = false, flat_end = true;

  // Inside if within the interpolated radius of some segment; the flat ends reject points
  // beyond the end planes.
  bool inside(const Vector3d& p) const {
    for (size_t i = 0; i + 1 < c.size(); ++i) {
      Vector3d d = c[i + 1] - c[i];
      double len2 = d.squaredNorm();
      double u = (p - c[i]).dot(d) / len2;
      if (flat_start && i == 0 && u < 0) continue;
      if (flat_end && i + 2 == c.size() && u > 1) continue;
      double uc = std::clamp(u, 0.0, 1.0);
      double rad = r[i] + uc * (r[i + 1] - r[i]);
      if ((p - (c[i] + uc * d)).squaredNorm() <= rad * rad) return true;
    }
    return false;
  }
};

json opening(const std::string& name, const std::string& kind, const Vector3d& centre,
             const Vector3d& outward, double diameter) {
  Vector3d n = outward.normalized();
  return {{"name", name},
          {"kind", kind},
          {"centre", {centre.x(), centre.y(), centre.z()}},
          {"normal", {n.x(), n.y(), n.z()}},
          {"diameter", diameter},
          {"area", kPi * diameter * diameter / 4}};
}

}  // namespace

std::shared_ptr<Schema> aorta_schema() {
  auto s = Schema::make("idealised aortic root and arch phantom");
  // Diameters of adults by CT: ascending ~30 mm, descending ~24 mm (Hager et al. 2002, J Thorac
  // Cardiovasc Surg 123:1060); arch radius of curvature ~30-40 mm; branches: brachiocephalic
  // ~12 mm, left common carotid ~8 mm, left subclavian ~10 mm (Wang et al. 2021 / Ouyang).
  s->number("voxel_mm", "mm", 1.0, 0.2, 3.0, "voxel size of the label map")
      .number("ascending_diameter_mm", "mm", 30.0, 10.0, 60.0, "ascending aorta diameter")
      .number("ascending_length_mm", "mm", 50.0, 10.0, 150.0, "inlet to the start of the arch")
      .number("arch_radius_mm", "mm", 35.0, 15.0, 80.0, "radius of the arch centreline")
      .number("descending_diameter_mm", "mm", 24.0, 10.0, 50.0, "descending aorta diameter")
      .number("descending_length_mm", "mm", 100.0, 20.0, 300.0, "end of the arch to the outlet")
      .number("brachiocephalic_diameter_mm", "mm", 12.0, 3.0, 25.0, "brachiocephalic trunk")
      .number("carotid_diameter_mm", "mm", 8.0, 3.0, 20.0, "left common carotid artery")
      .number("subclavian_diameter_mm", "mm", 10.0, 3.0, 20.0, "left subclavian artery")
      .number("branch_length_mm", "mm", 35.0, 10.0, 100.0, "branch length above the arch");
  return s;
}

Phantom make_aorta(const Config& c) {
  const double ra = 0.5 * c.number("ascending_diameter_mm");
  const double rd = 0.5 * c.number("descending_diameter_mm");
  const double La = c.number("ascending_length_mm");
  const double R = c.number("arch_radius_mm");
  const double Ld = c.number("descending_length_mm");
  const double Lb = c.number("branch_length_mm");
  VSPH_CHECK(R > std::max(ra, rd), "phantom.arch_radius_mm: " << R
                                       << " must exceed the aortic radius " << std::max(ra, rd));

  // Main vessel: ascending (y = 0), semicircular arch in the y-z plane, descending (y = 2R).
  Tube main;
  main.flat_start = true;
  main.c.push_back({0, 0, 0});
  main.r.push_back(ra);
  const int n_arch = 48;
  for (int i = 0; i <= n_arch; ++i) {
    double psi = kPi * i / n_arch;  // 0 at the ascending side, pi at the descending side
    main.c.push_back({0, R - R * std::cos(psi), La + R * std::sin(psi)});
    main.r.push_back(ra + (rd - ra) * i / n_arch);
  }
  main.c.push_back({0, 2 * R, La - Ld});
  main.r.push_back(rd);

  // Branches leave the top of the arch, brachiocephalic towards the patient's right (-x).
  struct B { const char* name; double psi, diameter, lateral; };
  const B branches[] = {{"brachiocephalic", 0.36 * kPi, c.number("brachiocephalic_diameter_mm"), -0.25},
                        {"left_carotid", 0.5 * kPi, c.number("carotid_diameter_mm"), 0.05},
                        {"left_subclavian", 0.64 * kPi, c.number("subclavian_diameter_mm"), 0.3}};
  std::vector<Tube> tubes{main};
  json openings = json::array();
  openings.push_back(opening("inlet", "inlet", {0, 0, 0}, {0, 0, -1}, 2 * ra));
  for (const B& b : branches) {
    Vector3d start(0, R - R * std::cos(b.psi), La + R * std::sin(b.psi));
    Vector3d dir = Vector3d(b.lateral, 0.15 * std::cos(b.psi), 1.0).normalized();
    Tube t;
    t.c = {start, start + (Lb + R * 0.0 + ra) * dir};
    t.r = {0.5 * b.diameter, 0.5 * b.diameter};
    tubes.push_back(t);
    openings.push_back(opening(b.name, "outlet", t.c[1], dir, b.diameter));
  }
  openings.push_back(opening("descending", "outlet", main.c.back(), {0, 0, -1}, 2 * rd));

  Vector3d lo(1e9, 1e9, 1e9), hi(-1e9, -1e9, -1e9);
  for (const Tube& t : tubes)
    for (size_t i = 0; i < t.c.size(); ++i) {
      lo = lo.cwiseMin(t.c[i] - Vector3d::Constant(t.r[i] + 3));
      hi = hi.cwiseMax(t.c[i] + Vector3d::Constant(t.r[i] + 3));
    }
  Phantom ph;
  ph.volume = LabelVolume(lo, hi, c.number("voxel_mm"));
  LabelVolume& v = ph.volume;
  for (int k = 0; k < v.size.z(); ++k)
    for (int j = 0; j < v.size.y(); ++j)
      for (int i = 0; i < v.size.x(); ++i) {
        Vector3d p = v.centre_mm(i, j, k);
        for (const Tube& t : tubes)
          if (t.inside(p)) {
            v.labels[v.index(i, j, k)] = kLabelLumen;
            break;
          }
      }
  ph.landmarks = {{"units", "mm"}, {"frame", "LPS"}, {"openings", openings},
                  {"requested", c.values()}};
  return ph;
}

}  // namespace vsph::phantom
