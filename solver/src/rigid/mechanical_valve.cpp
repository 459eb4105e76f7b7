#include "valvesph/solver/rigid/mechanical_valve.hpp"

#include <cmath>
#include <limits>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"

namespace vsph::solver::rigid {

namespace {

constexpr double kRad = 3.14159265358979323846 / 180.0;

// A valve that does not sit inside the lumen: particles past the lumen surface (from the
// nearest wall particle with normal and layer, as the wall-leak check measures it, beyond
// one spacing: through the first wall layer), or no fluid particle within the kernel support
// of any of its particles (nowhere near the lumen). Runs on the grid as setup sorted it.
void check_inside_lumen(const System& s, const std::string& file) {
  const ParticleStore& st = s.store;
  const BodyMask walls = fluid::leak_check_walls(st);
  BodyMask fluid = 0;
  for (size_t b = 0; b < st.bodies().size(); ++b)
    if (st.body(static_cast<int>(b)).kind == "fluid") fluid |= body_bit(static_cast<int>(b));
  const double* x = st.real("position");
  SoaPositions xs;  // for the vectorised neighbour search
  xs.assign(x, st.size());
  for (const BodyRange& b : st.bodies()) {
    if (b.kind != "rigid_body") continue;
    size_t outside = 0, worst = b.begin;
    double far = -std::numeric_limits<double>::infinity();
    bool near_fluid = false;
    for (size_t i = b.begin; i < b.end; ++i) {
      const fluid::WallDistance wd =
          walls ? fluid::past_lumen_surface(s, xs, x + 3 * i, i, walls) : fluid::WallDistance{};
      if (wd.wall != fluid::kNoWall && wd.distance > s.spacing) {
        ++outside;
        if (wd.distance > far) far = wd.distance, worst = i;
      }
      if (!near_fluid)
        s.grid.for_each_neighbour(
            x + 3 * i, x, fluid, i,
            [&](size_t, double, double, double, double) { near_fluid = true; });
    }
    const double* w = x + 3 * worst;
    VSPH_CHECK(outside == 0, file << ": body " << b.name << " (rigid_body): " << outside << " of "
                                  << b.end - b.begin << " particles lie past the lumen surface (up "
                                  << "to " << 1e3 * far << " mm, at (" << 1e3 * w[0] << ", "
                                  << 1e3 * w[1] << ", " << 1e3 * w[2]
                                  << ") mm): the valve does not sit inside the lumen");
    VSPH_CHECK(near_fluid, file << ": body " << b.name << " (rigid_body): no fluid particle within "
                                << "the kernel support of any of its " << b.end - b.begin
                                << " particles: the valve does not sit inside the lumen");
  }
}

// The rigid-body model with the leaflets' angles as the step scalar the metrics read.
class MechanicalValveModel : public RigidBodyModel {
 public:
  MechanicalValveModel(std::vector<RigidBodyParams> p, std::string file)
      : RigidBodyModel(std::move(p)), file_(std::move(file)) {}
  void setup(System& s) override {
    RigidBodyModel::setup(s);
    check_inside_lumen(s, file_);
  }
  void step_scalars(const System& s, json& j) const override {
    RigidBodyModel::step_scalars(s, j);
    json angles = json::array();
    for (const RigidBody& rb : bodies())
      if (rb.p.constraint == Constraint::Hinge) angles.push_back(rb.now.angle / kRad);
    j["valve_angle_deg"] = angles;
  }

 private:
  std::string file_;
};

double number_attribute(const BodyRange& b, const char* key, const std::string& file) {
  VSPH_CHECK(b.attributes.contains(key) && b.attributes[key].is_number(),
             file << ": body " << b.name << " (rigid_body): attribute " << key << " missing");
  return b.attributes[key].get<double>();
}

bool vector3(const json& j, Eigen::Vector3d& v) {
  if (!j.is_array() || j.size() != 3) return false;
  for (int a = 0; a < 3; ++a) {
    if (!j[a].is_number()) return false;
    v[a] = j[a].get<double>();
  }
  return std::isfinite(v.norm());
}

}  // namespace

const Binding<MechanicalValveSection>& mechanical_valve_binding() {
  static const Binding<MechanicalValveSection> bound = [] {
    Binding<MechanicalValveSection> b(
        "bileaflet mechanical valve (bodies of kind rigid_body from the particles)");
    b.number("restitution", "1", 0.0, 0.0, 1.0,
             "leaflet impact on a stop (the housing's closed / open angles): the rebound rate is "
             "this x the impact rate (0: the leaflet stops, 1: elastic)",
             &MechanicalValveSection::restitution);
    return b;
  }();
  return bound;
}

void declare_mechanical_valve(Schema& s) {
  s.section("mechanical_valve", mechanical_valve_binding().shared(),
            "rigid leaflets on hinges (aortic FSI paper eqs. 8-10)");
}

std::unique_ptr<Model> mechanical_valve_model(ParticleStore& st, const Config& valve, double rho0,
                                              double dp, const std::string& file) {
  std::vector<RigidBodyParams> params;
  MechanicalValveSection v;
  mechanical_valve_binding().read(valve, v);
  const double e = v.restitution;
  for (const BodyRange& b : st.bodies()) {
    if (b.kind != "rigid_body") continue;
    const std::string where = file + ": body " + b.name;
    VSPH_CHECK(b.attributes.contains("parts") && b.attributes["parts"].is_array() &&
                   !b.attributes["parts"].empty(),
               where << " (rigid_body): attribute parts missing (which particles move how)");
    VSPH_CHECK(st.has("part"), where << " (rigid_body): field part missing");
    const double density = number_attribute(b, "density", file);
    const double lo = number_attribute(b, "angle_closed_deg", file) * kRad;
    const double hi = number_attribute(b, "angle_open_deg", file) * kRad;
    const double start = number_attribute(b, "angle_initial_deg", file) * kRad;
    const json& parts = b.attributes["parts"];
    for (size_t k = 0; k < parts.size(); ++k) {
      const json& pj = parts[k];
      RigidBodyParams p;
      p.body = b.name;
      p.part = static_cast<int>(k);
      p.name = b.name + "/" + pj.value("name", std::to_string(k));
      p.density = density;
      if (pj.value("fixed", false)) {
        p.constraint = Constraint::Fixed;
      } else {
        p.constraint = Constraint::Hinge;
        VSPH_CHECK(pj.contains("hinge_axis") && vector3(pj["hinge_axis"], p.hinge.axis) &&
                       p.hinge.axis.norm() > 0.0,
                   where << ", " << p.name << ": hinge axis missing");
        VSPH_CHECK(pj.contains("hinge_point") && vector3(pj["hinge_point"], p.hinge.point),
                   where << ", " << p.name << ": hinge point missing");
        VSPH_CHECK(lo < hi, where << ": angle_closed_deg " << lo / kRad
                                  << " must be below angle_open_deg " << hi / kRad);
        VSPH_CHECK(start >= lo && start <= hi, where << ", " << p.name << ": starts at "
                                                     << start / kRad << " deg, outside its stops ["
                                                     << lo / kRad << ", " << hi / kRad << "] deg");
        p.hinge.angle0 = start, p.hinge.angle_min = lo, p.hinge.angle_max = hi;
        p.hinge.restitution = e;
      }
      params.push_back(p);
    }
    // To the fluid a rigid body's particles are dynamic boundary particles of its own density.
    st.add_real("mass", 1, "kg");
    double* m = st.real("mass");
    const double* vol = st.has("volume") ? st.real("volume") : nullptr;
    for (size_t i = b.begin; i < b.end; ++i) m[i] = rho0 * (vol ? vol[i] : dp * dp * dp);
  }
  if (params.empty()) return nullptr;
  return std::make_unique<MechanicalValveModel>(params, file);
}

}  // namespace vsph::solver::rigid
