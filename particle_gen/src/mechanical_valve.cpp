#include "valvesph/particle_gen/mechanical_valve.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::pgen {

namespace {

struct Cell {
  Vec3 p, n;
  double v;
  Eigen::Matrix3d frame;  // columns: local box axes
  Vec3 size;              // box edge lengths along them
  int part, layer, flags;
};

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

}  // namespace

MechanicalValve build_mechanical_valve(const MechanicalValveOptions& o) {
  const double dp = o.spacing;
  const Vec3 ez = o.axis.normalized();
  const Vec3 ex = (o.hinge_dir - ez * ez.dot(o.hinge_dir)).normalized();
  const Vec3 ey = ez.cross(ex);
  const double Ro = 0.5 * o.diameter, Ri = Ro - o.housing_thickness;
  VSPH_CHECK(Ri > 0, "mechanical_valve: housing_thickness_mm " << o.housing_thickness * 1e3
                                                               << " exceeds the radius");
  const double Rl = Ri - o.clearance, g = 0.5 * o.clearance, yh = o.hinge_offset * Ri;
  VSPH_CHECK(yh > g && yh < Rl, "mechanical_valve: hinge_offset "
                                    << o.hinge_offset << " puts the hinge off the leaflet");
  VSPH_CHECK(o.closed_angle < o.open_angle, "mechanical_valve: closed_angle_deg "
                                                << o.closed_angle * 180 / M_PI
                                                << " must be below open_angle_deg");
  const double theta = o.initial_angle >= 0 ? o.initial_angle : o.closed_angle;
  VSPH_CHECK(
      theta >= o.closed_angle - 1e-12 && theta <= o.open_angle + 1e-12,
      "mechanical_valve: initial_angle_deg " << theta * 180 / M_PI << " outside the angle stops");
  const double across = 2 * Rl / dp;
  VSPH_CHECK(o.leaflet_thickness >= 0.25 * dp || o.layers >= 1,
             "mechanical_valve: leaflet thickness too thin");
  VSPH_CHECK(across >= 8, "mechanical_valve: spacing " << dp * 1e3 << " mm too coarse: " << across
                                                       << " particles across the leaflet");

  std::vector<Cell> cells;
  // Housing: cylindrical cells r dr dphi dz (exact ring volume), at least `layers` radially.
  const int nr = std::max(o.layers, int(std::lround(o.housing_thickness / dp)));
  const int nz = std::max(o.layers, int(std::lround(o.housing_height / dp)));
  const double dr = o.housing_thickness / nr, dz = o.housing_height / nz;
  for (int k = 0; k < nr; ++k) {
    const double r = Ri + (k + 0.5) * dr;
    const int nphi = std::max(12, int(std::lround(2 * M_PI * r / dp)));
    const double dphi = 2 * M_PI / nphi;
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nphi; ++i) {
        const double phi = (i + 0.5) * dphi, z = -0.5 * o.housing_height + (j + 0.5) * dz;
        const Vec3 er = std::cos(phi) * ex + std::sin(phi) * ey;
        Cell c;
        c.p = o.centre + r * er + z * ez;
        c.n = k == 0 ? Vec3(-er) : er;
        c.v = r * dr * dphi * dz;
        c.frame.col(0) = er;
        c.frame.col(1) = ez.cross(er);
        c.frame.col(2) = ez;
        c.size = Vec3(dr, r * dphi, dz);
        c.part = 0;
        c.layer = k;
        c.flags = kFlagFixed;
        cells.push_back(c);
      }
  }
  // Leaflets: a square lattice in plate coordinates (x along the hinge, u across it).
  const double cth = std::cos(o.closed_angle);
  const double tau = o.leaflet_thickness;
  std::vector<RigidPart> parts(3);
  parts[0].name = "housing";
  parts[0].fixed = true;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;  // leaflet 1 on +y, leaflet 2 mirrored
    const Vec3 d = -s * std::cos(theta) * ey + std::sin(theta) * ez;  // hinge -> centre edge
    const Vec3 m = ex.cross(d).normalized() * s;
    const Vec3 hinge = o.centre + s * yh * ey;
    const int nx = int(std::ceil(Rl / dp));
    const double umin = (yh - Rl) / cth, umax = (yh - g) / cth;
    const int nu0 = int(std::floor(umin / dp)) - 1, nu1 = int(std::ceil(umax / dp)) + 1;
    for (int iu = nu0; iu <= nu1; ++iu)
      for (int ix = -nx; ix < nx; ++ix) {
        const double x = (ix + 0.5) * dp, u = (iu + 0.5) * dp;
        const double y = yh - u * cth;  // projected distance from the centre line when closed
        if (y < g || x * x + y * y > Rl * Rl) continue;
        for (int k = 0; k < o.layers; ++k) {
          const double w = (k + 0.5) * tau / o.layers - 0.5 * tau;
          Cell c;
          c.p = hinge + x * ex + u * d + w * m;
          c.n = (k == 0) ? Vec3(-m) : m;
          c.v = dp * dp * tau / o.layers;
          c.frame.col(0) = ex;
          c.frame.col(1) = d;
          c.frame.col(2) = m;
          c.size = Vec3(dp, dp, tau / o.layers);
          c.part = side + 1;
          c.layer = k;
          c.flags = 0;
          cells.push_back(c);
        }
      }
    RigidPart& P = parts[side + 1];
    P.name = "leaflet_" + std::to_string(side + 1);
    P.hinge_point = hinge;
    // Positive rotation about hinge_axis (right hand) opens the leaflet.
    P.hinge_axis = -s * ex;
  }

  // Mass properties from the particles; each particle's own box inertia is included.
  for (const Cell& c : cells) {
    RigidPart& P = parts[c.part];
    const double mc = o.density * c.v;
    P.mass += mc;
    P.com += mc * c.p;
  }
  for (auto& P : parts) P.com /= P.mass;
  for (const Cell& c : cells) {
    RigidPart& P = parts[c.part];
    const double mc = o.density * c.v;
    const Vec3 r = c.p - P.com;
    P.inertia += mc * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    const Vec3 s2 = c.size.cwiseProduct(c.size);
    const Eigen::Vector3d self(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
    P.inertia += c.frame * (mc / 12.0 * self).asDiagonal() * c.frame.transpose();
  }

  MechanicalValve mv;
  mv.parts = parts;
  Body& b = mv.body;
  b.name = "mechanical_valve";
  b.kind = "rigid_body";
  b.count = cells.size();
  b.fields.reserve(16);  // add() returns references into this vector
  auto& pos = b.add("position", 3, "m");
  auto& ref = b.add("reference_position", 3, "m");
  auto& nor = b.add("normal", 3, "1");
  auto& vol = b.add("volume", 1, "m^3");
  auto& mas = b.add("mass", 1, "kg");
  auto& prt = b.add("part", 1, "1", true);
  auto& lay = b.add("layer", 1, "1", true);
  auto& flg = b.add("flags", 1, "1", true);
  for (size_t i = 0; i < cells.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      pos.real[3 * i + k] = cells[i].p[k];
      ref.real[3 * i + k] = cells[i].p[k];
      nor.real[3 * i + k] = cells[i].n[k];
    }
    vol.real[i] = cells[i].v;
    mas.real[i] = o.density * cells[i].v;
    prt.ints[i] = cells[i].part;
    lay.ints[i] = cells[i].layer;
    flg.ints[i] = cells[i].flags;
  }
  json jp = json::array();
  for (const auto& P : parts) {
    json j{{"name", P.name}, {"mass", P.mass}, {"centre_of_mass", vec(P.com)}, {"fixed", P.fixed}};
    json I = json::array();
    for (int r = 0; r < 3; ++r) I.push_back({P.inertia(r, 0), P.inertia(r, 1), P.inertia(r, 2)});
    j["inertia"] = I;
    if (!P.fixed) {
      j["hinge_point"] = vec(P.hinge_point);
      j["hinge_axis"] = vec(P.hinge_axis);
    }
    jp.push_back(j);
  }
  b.attributes = {{"parts", jp},
                  {"density", o.density},
                  {"angle_closed_deg", o.closed_angle * 180 / M_PI},
                  {"angle_open_deg", o.open_angle * 180 / M_PI},
                  {"angle_initial_deg", theta * 180 / M_PI},
                  {"angle_definition",
                   "leaflet plane against the valve plane; a positive "
                   "rotation about hinge_axis opens"},
                  {"centre", vec(o.centre)},
                  {"axis", vec(ez)},
                  {"diameter", o.diameter},
                  {"inertia_about", "each part's centre of mass, world axes"}};
  return mv;
}

}  // namespace vsph::pgen
