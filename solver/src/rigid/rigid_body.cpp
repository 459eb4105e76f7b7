#include "valvesph/solver/rigid/rigid_body.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::solver::rigid {

namespace {

using Vec = Eigen::Vector3d;
using Mat = Eigen::Matrix3d;

constexpr const char* kOffset = "rigid_offset";
constexpr double kDeg = 180.0 / 3.14159265358979323846;

json to_json(const Vec& v) { return json::array({v.x(), v.y(), v.z()}); }
Vec vec_of(const json& j) {
  return Vec(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}
json to_json(const Mat& m) {
  json j = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) j.push_back(m(r, c));
  return j;
}
Mat mat_of(const json& j) {
  Mat m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j.at(3 * r + c).get<double>();
  return m;
}

// Rotation by the vector w (angle |w| about w / |w|).
Mat rotation(const Vec& w) {
  const double a = w.norm();
  return a > 0.0 ? Mat(Eigen::AngleAxisd(a, w / a)) : Mat::Identity();
}

// Angular velocity from the angular momentum: Omega = R I0^-1 R^T L (I = R I0 R^T).
Vec omega_of(const Mat& r, const Vec& l, const Mat& inertia0) {
  return r * inertia0.ldlt().solve(r.transpose() * l);
}

const char* constraint_name(Constraint c) {
  return c == Constraint::Free ? "free" : c == Constraint::Fixed ? "fixed" : "hinge";
}

// Calls f(i) for the particles of the store that belong to rb (its body, and its part if set).
template <class F>
void for_each_member(const ParticleStore& st, const RigidBody& rb, F&& f) {
  const BodyRange& br = st.body(rb.b);
  const int32_t* part = rb.p.part >= 0 ? st.ints("part") : nullptr;
  for (size_t i = br.begin; i < br.end; ++i)
    if (!part || part[i] == rb.p.part) f(i);
}

// The hinge's pose from its angle: rotation about the axis through the point.
void hinge_pose(const RigidBody& rb, BodyState& st) {
  const Hinge& h = rb.p.hinge;
  st.r = rotation((st.angle - h.angle0) * h.axis);
  st.x = h.point + st.r * (rb.x0 - h.point);
  st.v = (st.rate * h.axis).cross(st.x - h.point);
}

}  // namespace

Constraint constraint_from_string(const std::string& name) {
  if (name == "free") return Constraint::Free;
  if (name == "fixed") return Constraint::Fixed;
  VSPH_CHECK(name == "hinge",
             "rigid body constraint '" << name << "' unknown (free, fixed, hinge)");
  return Constraint::Hinge;
}

Vec RigidBody::omega() const {
  if (p.constraint == Constraint::Hinge) return now.rate * p.hinge.axis;
  if (p.constraint == Constraint::Fixed) return Vec::Zero();
  return omega_of(now.r, now.l, inertia0);
}

RigidBodyModel::RigidBodyModel(std::vector<RigidBodyParams> bodies) {
  for (RigidBodyParams& p : bodies) {
    RigidBody rb;
    if (p.name.empty()) p.name = p.part >= 0 ? p.body + "/" + std::to_string(p.part) : p.body;
    rb.p = std::move(p);
    bodies_.push_back(std::move(rb));
  }
}

void RigidBodyModel::setup(System& s) {
  ParticleStore& st = s.store;
  st.add_real(kOffset, 3, "m", {}, false);
  st.add_real("mass", 1, "kg");
  std::vector<int> owner(st.size(), -1);
  const double* vol = st.has("volume") ? st.real("volume") : nullptr;
  const double dp_dim = std::pow(s.spacing, s.kernel.dim);
  const double* x = st.real("position");
  const double* v = st.real("velocity");
  double* off = st.real(kOffset);
  for (size_t k = 0; k < bodies_.size(); ++k) {
    RigidBody& rb = bodies_[k];
    const std::string& n = rb.p.name;
    rb.b = s.body(rb.p.body);
    VSPH_CHECK(rb.b >= 0, "rigid body '" << n << "': no body '" << rb.p.body << "'");
    VSPH_CHECK(rb.p.part < 0 || st.has("part"),
               "rigid body '" << n << "': body '" << rb.p.body << "' has no field part");
    VSPH_CHECK(rb.p.density > 0.0,
               "rigid body '" << n << "': density " << rb.p.density << " kg/m^3 must be positive");
    VSPH_CHECK(vol || s.spacing > 0.0,
               "rigid body '" << n << "': no field volume and no particle spacing");
    // Mass properties of the particles, each a cube (square in 2-D) of its volume with its own
    // inertia m a^2 / 6 about its centre, so a block of lattice particles is exact.
    double m = 0.0;
    Vec c = Vec::Zero(), p = Vec::Zero();
    for_each_member(st, rb, [&](size_t i) {
      VSPH_CHECK(owner[i] < 0, "rigid body '" << n << "': particles shared with rigid body '"
                                              << bodies_[static_cast<size_t>(owner[i])].p.name
                                              << "'");
      owner[i] = static_cast<int>(k);
      const double mi = rb.p.density * (vol ? vol[i] : dp_dim);
      m += mi;
      c += mi * Vec(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
      p += mi * Vec(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    });
    VSPH_CHECK(m > 0.0, "rigid body '" << n << "': no particles");
    rb.mass = m;
    rb.x0 = c / m;
    Mat inertia = Mat::Zero(), points = Mat::Zero();  // with and without the cubes' own
    Vec l = Vec::Zero();
    double reach = 0.0;
    const Hinge& h = rb.p.hinge;
    for_each_member(st, rb, [&](size_t i) {
      const double vi = vol ? vol[i] : dp_dim;
      const double mi = rb.p.density * vi;
      const Vec r = Vec(x[3 * i], x[3 * i + 1], x[3 * i + 2]) - rb.x0;
      const double a2 = std::pow(vi, 2.0 / s.kernel.dim);
      points += mi * (r.squaredNorm() * Mat::Identity() - r * r.transpose());
      inertia += mi * a2 / 6.0 * Mat::Identity();
      l += mi * r.cross(Vec(v[3 * i], v[3 * i + 1], v[3 * i + 2]) - p / m);
      for (int a = 0; a < 3; ++a) off[3 * i + a] = r[a];
      const Vec arm = rb.p.constraint == Constraint::Hinge
                          ? Vec(r + rb.x0 - h.point - (r + rb.x0 - h.point).dot(h.axis) * h.axis)
                          : r;
      reach = std::max(reach, arm.norm());
    });
    inertia += points;
    rb.inertia0 = inertia;
    rb.reach = reach;
    rb.now = BodyState{};
    rb.now.x = rb.x0;
    if (rb.p.constraint == Constraint::Free) {
      VSPH_CHECK(inertia.determinant() > 0.0,
                 "rigid body '" << n << "': its particles lie on a line (no inertia)");
      rb.now.v = p / m;
      // The particles' velocities carry no spin of their own: Omega from the point masses'
      // inertia (the full one where they lie on a line), L = I Omega.
      const bool line = points.determinant() <= 1e-12 * inertia.determinant();
      rb.now.l = inertia * (line ? inertia : points).ldlt().solve(l);
    } else if (rb.p.constraint == Constraint::Hinge) {
      const double len = h.axis.norm();
      VSPH_CHECK(len > 0.0 && std::isfinite(len), "rigid body '" << n << "': hinge axis missing");
      rb.p.hinge.axis /= len;
      const Vec a = rb.p.hinge.axis;
      VSPH_CHECK(h.angle_min < h.angle_max, "rigid body '" << n << "': angle stops "
                                                           << h.angle_min * kDeg << " > "
                                                           << h.angle_max * kDeg << " deg");
      VSPH_CHECK(h.angle0 >= h.angle_min && h.angle0 <= h.angle_max,
                 "rigid body '" << n << "': starts at " << h.angle0 * kDeg
                                << " deg, outside its stops [" << h.angle_min * kDeg << ", "
                                << h.angle_max * kDeg << "] deg");
      VSPH_CHECK(h.restitution >= 0.0 && h.restitution <= 1.0,
                 "rigid body '" << n << "': restitution " << h.restitution << " outside [0, 1]");
      const Vec d = rb.x0 - h.point - (rb.x0 - h.point).dot(a) * a;
      // Parallel-axis theorem: I_axis = a^T I_c a + M d^2.
      rb.inertia_axis = a.dot(inertia * a) + m * d.squaredNorm();
      VSPH_CHECK(rb.inertia_axis > 0.0, "rigid body '" << n << "': lies on its hinge axis");
      // The particles' angular momentum about the axis over their point-mass inertia.
      const Vec lp = l + (rb.x0 - h.point).cross(p);
      rb.now.angle = h.angle0;
      rb.now.rate = a.dot(lp) / (a.dot(points * a) + m * d.squaredNorm());
      hinge_pose(rb, rb.now);
    }
    rb.angle_lo = rb.angle_hi = rb.now.angle;
    rb.start = rb.now;
    s.body_dynamics(rb.b).motion = Motion::Driven;
  }
  // Every particle of a body moved here belongs to one of its rigid bodies.
  for (const RigidBody& rb : bodies_) {
    const BodyRange& br = st.body(rb.b);
    for (size_t i = br.begin; i < br.end; ++i)
      VSPH_CHECK(owner[i] >= 0, "rigid body '" << rb.p.name << "': particle " << i - br.begin
                                               << " of body '" << br.name
                                               << "' belongs to no rigid body (its part)");
  }
  // A fixed body keeps its particles where they are (placing them again would move them by
  // round-off), at rest.
  for (const RigidBody& rb : bodies_)
    if (rb.p.constraint != Constraint::Fixed)
      place(s, rb);
    else
      for_each_member(st, rb, [&](size_t i) { std::fill_n(st.real("velocity") + 3 * i, 3, 0.0); });
}

void RigidBodyModel::compute(System& s) {
  const ParticleStore& st = s.store;
  const double* x = st.real("position");
  const double* acc = st.real("acceleration");
  const double* m = st.real("mass");
  const Vec g(s.gravity[0], s.gravity[1], s.gravity[2]);
  for (RigidBody& rb : bodies_) {
    // Moments about the centre of mass (hinge: about the hinge point, which does not move).
    const Vec o = rb.p.constraint == Constraint::Hinge ? rb.p.hinge.point : rb.now.x;
    // Aortic FSI paper eq. 8-9: F = sum_k m_k f_k (+ M g), T = sum_k (r_k - R_0) x m_k f_k.
    Vec f = Vec::Zero(), t = Vec::Zero();
    for_each_member(st, rb, [&](size_t i) {
      const Vec fi = m[i] * Vec(acc[3 * i], acc[3 * i + 1], acc[3 * i + 2]);
      f += fi;
      t += (Vec(x[3 * i], x[3 * i + 1], x[3 * i + 2]) - o).cross(fi);
    });
    rb.fluid_force = f;
    rb.fluid_torque = t;
    rb.force = f + rb.mass * g;
    rb.torque = t + (rb.now.x - o).cross(rb.mass * g);
    rb.force_t = s.eval_time;
  }
}

void RigidBodyModel::integrate(System& s, Update u, double dt) {
  for (RigidBody& rb : bodies_) {
    if (rb.p.constraint == Constraint::Fixed) continue;
    BodyState& now = rb.now;
    if (u == Update::HalfStep) rb.start = now;  // the state at t^n
    const BodyState& n0 = rb.start;
    if (rb.p.constraint == Constraint::Free) {
      // Eq. 8, M dV/dt = F, and eq. 9 as dL/dt = T (L = I Omega: the gyroscopic term kept), in
      // the integrator's position-Verlet form (x^{n+1} = x^n + dt (v^n + v^{n+1}) / 2).
      const Vec a = rb.force / rb.mass;
      const Vec w0 = omega_of(n0.r, n0.l, rb.inertia0);
      if (u == Update::HalfStep) {
        now.x += 0.5 * dt * now.v;
        now.v += 0.5 * dt * a;
        now.r = rotation(0.5 * dt * w0) * n0.r;
        now.l += 0.5 * dt * rb.torque;
      } else if (u == Update::FullStep) {
        now.v = n0.v + dt * a;
        now.x = n0.x + 0.5 * dt * (n0.v + now.v);
        now.l = n0.l + dt * rb.torque;
        // Second half turn at the end rate Omega^{n+1} = Omega(R^{n+1}, L^{n+1}), implicit in
        // R^{n+1}: a few fixed-point passes (each gains a factor |Omega| dt), so that the two
        // halves are symmetric and the update second order.
        const Mat r_half = now.r;
        Vec w1 = omega_of(r_half, now.l, rb.inertia0);
        for (int it = 0; it < 4; ++it)
          w1 = omega_of(rotation(0.5 * dt * w1) * r_half, now.l, rb.inertia0);
        now.r = rotation(0.5 * dt * w1) * r_half;
      } else {
        now.x += dt * now.v + 0.5 * dt * dt * a;
        now.v += dt * a;
        now.r = rotation(dt * omega_of(now.r, now.l, rb.inertia0)) * now.r;
        now.l += dt * rb.torque;
      }
    } else {
      // One degree of freedom: I_axis d^2theta/dt^2 = a . T about the hinge point.
      const Hinge& h = rb.p.hinge;
      const double alpha = h.axis.dot(rb.torque) / rb.inertia_axis;
      if (u == Update::HalfStep) {
        now.angle += 0.5 * dt * now.rate;
        now.rate += 0.5 * dt * alpha;
      } else if (u == Update::FullStep) {
        now.rate = n0.rate + dt * alpha;
        now.angle = n0.angle + 0.5 * dt * (n0.rate + now.rate);
      } else {
        now.angle += dt * now.rate + 0.5 * dt * dt * alpha;
        now.rate += dt * alpha;
      }
      // Stops: held at the stop; arriving, an inelastic impact reverses the rate times e. A
      // rate into the stop no larger than the load builds in two steps is a body resting on it
      // (pressed by its load: no rebound, no impact; else it would bounce on in ever smaller
      // impacts); so is every mid-step state at the stop.
      const bool above = now.angle > h.angle_max, below = now.angle < h.angle_min;
      if (above || below) {
        const double stop = above ? h.angle_max : h.angle_min;
        const bool into = above ? now.rate > 0.0 : now.rate < 0.0;
        now.angle = stop;
        if (into && (u == Update::HalfStep || std::fabs(now.rate) <= 2.0 * dt * std::fabs(alpha))) {
          now.rate = 0.0;
        } else if (into) {
          const double before = now.rate;
          now.rate = -h.restitution * before;
          ++rb.impacts;
          rb.last_impact_rate = before;
          rb.last_rebound_rate = now.rate;
          rb.last_impact_time = s.time + dt;
        }
      }
      if (u != Update::HalfStep) {
        rb.angle_lo = std::min(rb.angle_lo, now.angle);
        rb.angle_hi = std::max(rb.angle_hi, now.angle);
      }
      hinge_pose(rb, now);
    }
    place(s, rb);
  }
}

void RigidBodyModel::place(System& s, const RigidBody& rb) const {
  ParticleStore& st = s.store;
  double* x = st.real("position");
  double* v = st.real("velocity");
  const double* off = st.real(kOffset);
  const Vec w = rb.omega();
  // Aortic FSI paper eq. 10: u_k = V + Omega x (r_k - R_0), with r_k - R_0 = R offset_k.
  for_each_member(st, rb, [&](size_t i) {
    const Vec r = rb.now.r * Vec(off[3 * i], off[3 * i + 1], off[3 * i + 2]);
    const Vec xi = rb.now.x + r, vi = rb.now.v + w.cross(r);
    for (int a = 0; a < 3; ++a) x[3 * i + a] = xi[a], v[3 * i + a] = vi[a];
  });
}

double RigidBodyModel::max_dt(const System& s) const {
  double dt = std::numeric_limits<double>::infinity();
  const double h = s.kernel.h;
  for (const RigidBody& rb : bodies_) {
    if (rb.p.constraint == Constraint::Fixed) continue;
    // Largest particle speed and acceleration of the body: |V| + |Omega| R, |A| + |alpha| R
    // + |Omega|^2 R; a particle moves at most cfl h a step (CFL and force limits as the fluid's).
    const Vec w = rb.omega();
    double alpha = 0.0;
    if (rb.p.constraint == Constraint::Hinge)
      alpha = std::fabs(rb.p.hinge.axis.dot(rb.torque)) / rb.inertia_axis;
    else
      alpha = (rb.now.r * rb.inertia0.ldlt().solve(rb.now.r.transpose() * rb.torque)).norm();
    const double vmax = rb.now.v.norm() + w.norm() * rb.reach;
    const double amax = (rb.p.constraint == Constraint::Hinge ? 0.0 : rb.force.norm() / rb.mass) +
                        (alpha + w.squaredNorm()) * rb.reach;
    if (vmax > 0.0) dt = std::min(dt, rb.p.cfl * h / vmax);
    if (amax > 0.0) dt = std::min(dt, rb.p.cfl * std::sqrt(h / amax));
  }
  return dt;
}

void RigidBodyModel::step_scalars(const System&, json& j) const {
  json& all = j["rigid_bodies"];
  for (const RigidBody& rb : bodies_) {
    json b{{"velocity", to_json(rb.now.v)},
           {"angular_velocity", to_json(rb.omega())},
           {"fluid_force", to_json(rb.fluid_force)},
           {"fluid_torque", to_json(rb.fluid_torque)},
           {"force", to_json(rb.force)},
           {"torque", to_json(rb.torque)},
           {"centre_of_mass", to_json(rb.now.x)}};
    if (rb.p.constraint == Constraint::Hinge) {
      b["angle_deg"] = rb.now.angle * kDeg;
      b["angular_rate"] = rb.now.rate;
      b["hinge_torque"] = rb.p.hinge.axis.dot(rb.torque);
    }
    all[rb.p.name] = b;
  }
}

void RigidBodyModel::summarize(const System&, json& summary, double) const {
  json& all = summary["rigid_bodies"];
  for (const RigidBody& rb : bodies_) {
    json b{{"constraint", constraint_name(rb.p.constraint)},
           {"mass_kg", rb.mass},
           {"final_fluid_force_N", to_json(rb.fluid_force)}};
    if (rb.p.constraint == Constraint::Hinge) {
      const Hinge& h = rb.p.hinge;
      b["inertia_about_axis_kg_m2"] = rb.inertia_axis;
      b["stops_deg"] = {h.angle_min * kDeg, h.angle_max * kDeg};
      b["restitution"] = h.restitution;
      b["angle_range_deg"] = {rb.angle_lo * kDeg, rb.angle_hi * kDeg};
      b["final_angle_deg"] = rb.now.angle * kDeg;
      b["impacts"] = rb.impacts;
      if (rb.impacts) {
        b["last_impact_time_s"] = rb.last_impact_time;
        b["last_impact_rate_rad_s"] = rb.last_impact_rate;
        b["last_rebound_rate_rad_s"] = rb.last_rebound_rate;
      }
    }
    all[rb.p.name] = b;
  }
}

json RigidBodyModel::state() const {
  json out = json::object();
  for (const RigidBody& rb : bodies_) {
    out[rb.p.name] = {{"x", to_json(rb.now.x)},
                      {"v", to_json(rb.now.v)},
                      {"r", to_json(rb.now.r)},
                      {"l", to_json(rb.now.l)},
                      {"angle", rb.now.angle},
                      {"rate", rb.now.rate},
                      {"mass", rb.mass},
                      {"x0", to_json(rb.x0)},
                      {"inertia0", to_json(rb.inertia0)},
                      {"inertia_axis", rb.inertia_axis},
                      {"reach", rb.reach},
                      {"fluid_force", to_json(rb.fluid_force)},
                      {"fluid_torque", to_json(rb.fluid_torque)},
                      {"force", to_json(rb.force)},
                      {"torque", to_json(rb.torque)},
                      {"impacts", rb.impacts},
                      {"impact", {rb.last_impact_rate, rb.last_rebound_rate, rb.last_impact_time}},
                      {"angle_range", {rb.angle_lo, rb.angle_hi}}};
  }
  return out;
}

void RigidBodyModel::restore(const json& j) {
  for (RigidBody& rb : bodies_) {
    VSPH_CHECK(j.contains(rb.p.name),
               "checkpoint has no state of rigid body '" << rb.p.name << "'");
    const json& b = j[rb.p.name];
    rb.now.x = vec_of(b["x"]);
    rb.now.v = vec_of(b["v"]);
    rb.now.r = mat_of(b["r"]);
    rb.now.l = vec_of(b["l"]);
    rb.now.angle = b["angle"];
    rb.now.rate = b["rate"];
    rb.mass = b["mass"];
    rb.x0 = vec_of(b["x0"]);
    rb.inertia0 = mat_of(b["inertia0"]);
    rb.inertia_axis = b["inertia_axis"];
    rb.reach = b["reach"];
    rb.fluid_force = vec_of(b["fluid_force"]);
    rb.fluid_torque = vec_of(b["fluid_torque"]);
    rb.force = vec_of(b["force"]);
    rb.torque = vec_of(b["torque"]);
    rb.impacts = b["impacts"];
    rb.last_impact_rate = b["impact"][0];
    rb.last_rebound_rate = b["impact"][1];
    rb.last_impact_time = b["impact"][2];
    rb.angle_lo = b["angle_range"][0];
    rb.angle_hi = b["angle_range"][1];
    rb.start = rb.now;
  }
}

}  // namespace vsph::solver::rigid
