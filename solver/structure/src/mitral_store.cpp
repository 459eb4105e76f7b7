// The mitral valve on a System: its bodies in the store (the results' and the checkpoint's
// fields), the model's life cycle around its own leaflet step, and its checkpoint state.
#include <algorithm>
#include <string>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/core/stress.hpp"
#include "valvesph/solver/integrator.hpp"
#include "valvesph/solver/parallel.hpp"
#include "valvesph/structure/mitral_model.hpp"
#include "valvesph/structure/tlsph_deformation.hpp"
#include "valvesph/structure/tlsph_reference.hpp"

namespace vsph::structure {

using solver::ParticleStore;
using solver::System;

namespace {

constexpr const char* kLeaflets = "leaflets";
constexpr const char* kChordae = "chordae";

// The first store index of body `name`, after checking it holds `count` particles in their
// particle-file order (ids ascending by one); `check_order` false: the O(1) part only (the
// integrator never sorts a store whose models visit no neighbours, checked in setup).
size_t body_start(const System& s, const char* name, size_t count, bool check_order = false) {
  const int b = s.body(name);
  VSPH_CHECK(b >= 0, "mitral valve: the store has no body " << name << " (populate() first)");
  const solver::BodyRange& r = s.store.body(b);
  VSPH_CHECK(r.size() == count, "mitral valve: body " << name << " has " << r.size()
                                                      << " particles, the model " << count);
  if (check_order && s.store.has("id")) {
    const int32_t* id = s.store.ints("id");
    for (size_t i = r.begin + 1; i < r.end; ++i)
      VSPH_CHECK(id[i] == id[i - 1] + 1,
                 "mitral valve: body " << name
                                       << " was reordered in the store (the leaflets keep "
                                          "their order; sorting them with a fluid is not built)");
  }
  return r.begin;
}

void put(double* f, size_t i, const Vec3& v) {
  for (int a = 0; a < 3; ++a) f[3 * i + a] = v[a];
}

Vec3 get(const double* f, size_t i) { return Vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]); }

}  // namespace

std::vector<std::string> MitralModel::output_fields() {
  return {"position",
          "velocity",
          "deformation_gradient",
          "first_piola",
          "cauchy_stress",
          "contact",
          "contact_pressure",
          "leaflet_id",
          "region",
          "flags",
          "volume",
          "force",
          "papillary_tip",
          "anchor",
          "stiffness"};
}

MitralModel& MitralModel::add_to(System& s, const ParticleSet& particles,
                                 const MitralOptions& options) {
  auto owned = std::make_unique<MitralModel>(particles, options);
  MitralModel& m = *owned;
  m.populate(s.store);
  s.add(std::move(owned));
  s.time = m.time();
  return m;
}

void MitralModel::populate(ParticleStore& st) const {
  VSPH_CHECK(st.size() == 0 && st.bodies().empty(), "mitral valve: the store must start empty");
  const int L = st.add_body(kLeaflets, "elastic_solid");
  const int C = st.add_body(kChordae, "chord");
  const std::vector<std::string> l{kLeaflets}, c{kChordae};
  // results.h5 (docs/contracts.md)
  st.add_real("position", 3, "m", l);
  st.add_real("velocity", 3, "m/s", l);
  st.add_real("deformation_gradient", 9, "1", l);
  st.add_real("first_piola", 9, "Pa", l);
  st.add_real("cauchy_stress", 9, "Pa", l);
  st.add_int("contact", 1, "1", l);
  st.add_real("contact_pressure", 1, "Pa", l);
  st.add_int("leaflet_id", 1, "1", l);
  st.add_int("region", 1, "1", l);
  st.add_int("flags", 1, "1", l);
  st.add_real("volume", 1, "m^3", l);  // reference volume (constant between remodellings)
  st.add_real("force", 1, "N", c);
  st.add_real("papillary_tip", 3, "m", c);
  st.add_int("anchor", 1, "1", c);
  st.add_real("stiffness", 1, "N/m", c);  // 0: ruptured (the chord is gone)
  // checkpoints only: a remodelled valve's reference shape and chord lengths
  st.add_real("reference_position", 3, "m", l, false);
  st.add_real("solid_mass", 1, "kg", l, false);  // thickness-keeping remodelling grows it
  st.add_real("face_area", 1, "m^2", l, false);
  st.add_real("reference_normal", 3, "1", l, false);
  st.add_real("rest_length", 1, "m", c, false);
  const size_t l0 = st.append(L, body_.size()), c0 = st.append(C, chords_.size());
  int32_t *lid = st.ints("leaflet_id"), *reg = st.ints("region"), *fl = st.ints("flags");
  for (size_t i = 0; i < body_.size(); ++i) {
    lid[l0 + i] = leaflet_id_[i];
    reg[l0 + i] = region_[i];
    fl[l0 + i] = flags_[i];
  }
  int32_t* an = st.ints("anchor");
  for (size_t k = 0; k < chords_.size(); ++k) an[c0 + k] = chords_[k].anchor;
}

void MitralModel::setup(System& s) {
  // the leaflets keep their particle-file order: no model may need the store sorted
  for (const auto& m : s.models)
    VSPH_CHECK(!m->needs_neighbours(),
               "mitral valve: model " << m->name() << " visits store neighbours, which sorts the "
                                      << "store; the leaflets beside such a model (a fluid) are "
                                         "not built");
  body_start(s, kLeaflets, body_.size(), true);
  body_start(s, kChordae, chords_.size(), true);
  s.body_dynamics(s.body(kLeaflets)).motion = solver::Motion::Driven;
  s.body_dynamics(s.body(kChordae)).motion = solver::Motion::Fixed;
  copy_to_store(s);
}

void MitralModel::copy_from_store(const System& s) {
  const size_t l0 = body_start(s, kLeaflets, body_.size());
  const double *x = s.store.real("position"), *v = s.store.real("velocity");
  solver::parallel_for(0, body_.size(), [&](size_t i) {
    body_.x[i] = get(x, l0 + i);
    body_.v[i] = get(v, l0 + i);
  });
}

void MitralModel::copy_to_store(System& s) const {
  const size_t l0 = body_start(s, kLeaflets, body_.size());
  double *x = s.store.real("position"), *v = s.store.real("velocity");
  // a copy each step: serial (a parallel region costs more than it saves at these sizes)
  for (size_t i = 0; i < body_.size(); ++i) {
    put(x, l0 + i, body_.x[i]);
    put(v, l0 + i, body_.v[i]);
  }
}

void MitralModel::integrate(System& s, solver::Update u, double dt) {
  if (u == solver::Update::HalfStep) return;  // one update of the whole step
  // the model owns its bodies' x and v (no other model moves them): it writes them to the
  // store after each step and reads them back only on restore
  // the System's step is at most max_dt's limit at this state (no sub-stepping is built)
  VSPH_CHECK(dt <= limit_, "mitral valve: a step of " << dt << " s exceeds the leaflets' limit of "
                                                      << limit_
                                                      << " s (sub-stepping is not built)");
  try {
    advance_by(dt);
  } catch (const Error& e) {
    throw solver::BlowUp("step " + std::to_string(s.step + 1) + ", t = " + std::to_string(t_) +
                         " s: " + e.what());
  }
  ++steps_this_run_;
  copy_to_store(s);
}

void MitralModel::end_step(System&) {
  if (remodels_ == remodels_logged_) return;
  remodels_logged_ = remodels_;
  const auto& r = thickness_ratio_;
  log::info() << "remodelled at t = " << t_ << " s: thickness / segmented min " << r[0] << ", mean "
              << r[1] << ", max " << r[2];
}

void MitralModel::before_write(System& s) {
  ParticleStore& st = s.store;
  const size_t l0 = body_start(s, kLeaflets, body_.size());
  const size_t c0 = body_start(s, kChordae, chords_.size());
  double *F = st.real("deformation_gradient"), *P = st.real("first_piola"),
         *S = st.real("cauchy_stress"), *cp = st.real("contact_pressure"), *vol = st.real("volume"),
         *X = st.real("reference_position"), *m = st.real("solid_mass"), *a0 = st.real("face_area"),
         *n0 = st.real("reference_normal");
  int32_t* c = st.ints("contact");
  const double J = solver::parallel_min(0, body_.size(), 1.0,
                                        [&](size_t i) { return body_.F[i].determinant(); });
  if (!(J > 0.0))
    throw solver::BlowUp("t = " + std::to_string(t_) +
                         " s: a leaflet particle is inverted (det F = " + std::to_string(J) + ")");
  solver::parallel_for(0, body_.size(), [&](size_t i) {
    const size_t k = l0 + i;
    const Mat3 Pi = first_piola(model_.material, body_.F[i]);
    const Mat3 sig = cauchy_stress(body_.F[i], Pi);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        F[9 * k + 3 * a + b] = body_.F[i](a, b);
        P[9 * k + 3 * a + b] = Pi(a, b);
        S[9 * k + 3 * a + b] = sig(a, b);
      }
    c[k] = state_.contact.empty() ? 0 : state_.contact[i];
    cp[k] = state_.contact_pressure.empty() ? 0.0 : state_.contact_pressure[i];
    vol[k] = body_.volume[i];
    put(X, k, body_.X[i]);
    m[k] = body_.mass[i];
    a0[k] = body_.area0[i];
    put(n0, k, body_.normal0[i]);
  });
  double *f = st.real("force"), *tp = st.real("papillary_tip"), *K = st.real("stiffness"),
         *rest = st.real("rest_length");
  const std::vector<Vec3> tips = papillary_tips(t_);
  for (size_t k = 0; k < chords_.size(); ++k) {
    f[c0 + k] = tension_.empty() ? 0.0 : tension_[k];
    put(tp, c0 + k, tips[chords_[k].papillary] + chords_[k].tip_offset);
    K[c0 + k] = chords_[k].stiffness;
    rest[c0 + k] = chords_[k].rest_length;
  }
}

void MitralModel::step_scalars(const System&, json& j) const {
  const std::vector<Vec3> tips = papillary_tips(t_);
  j["transvalvular_pressure"] = transvalvular_pressure(t_);
  j["papillary_tips"] = {{tips[0].x(), tips[0].y(), tips[0].z()},
                         {tips[1].x(), tips[1].y(), tips[1].z()}};
  j["contact_pairs"] = state_.stats.pairs;
  j["kinetic_energy"] = body_.kinetic_energy() / opt_.mass_scaling;
  j["max_speed"] = max_speed(body_);
}

void MitralModel::summarize(const System& s, json& summary, double wall_s) const {
  double max_stress = 0.0;
  for (size_t i = 0; i < body_.size(); ++i)
    max_stress = std::max(max_stress, max_principal_stress(cauchy_stress(
                                          body_.F[i], first_piola(model_.material, body_.F[i]))));
  const double work = double(steps_this_run_) * double(body_.size());
  // where this run's wall time went: the step's phases, and the rest (outputs, checkpoints)
  const PhaseTimes& tm = state_.times;
  const json phases = {{"deformation", tm.deformation},
                       {"stress_and_viscosity", tm.internal},
                       {"hourglass", tm.hourglass},
                       {"pressure_and_chords", tm.external},
                       {"integrate", tm.integrate},
                       {"contact_search", tm.contact_search},
                       {"contact_impulses", tm.contact_impulses},
                       {"chord_obstacles", tm.obstacles},
                       {"outside_steps", std::max(0.0, wall_s - tm.total())}};
  const auto& r = thickness_ratio_;
  summary["structure"] = {
      {"leaflet_particles", body_.size()},
      {"chords", chords_.size()},
      {"pathology", opt_.pathology},
      {"preload_s", preload_},
      {"remodels", remodels_},
      // thickness / segmented thickness at the last reset
      {"remodel_thickness_ratio", {{"min", r[0]}, {"mean", r[1]}, {"max", r[2]}}},
      {"steps", s.step},
      {"wall_s", wall_s},
      {"particle_steps_per_s", wall_s > 0 ? work / wall_s : 0.0},
      {"threads", solver::thread_count()},
      {"phase_seconds", phases},
      // contact candidate searches (Verlet list rebuilds) in this run
      {"contact_searches", state_.contact_cache.searches},
      {"final_max_principal_stress_pa", max_stress}};
  log::info() << "structure: " << s.step << " steps, " << steps_this_run_ << " in this run ("
              << wall_s << " s)";
}

json MitralModel::state() const {
  return {{"time", t_},
          {"start_time", t0_},
          {"particles", body_.size()},
          {"chords", chords_.size()},
          {"pathology", opt_.pathology},
          {"remodels", remodels_},
          {"closest_spacing", closest_},
          {"remodel_thickness_ratio", thickness_ratio_}};
}

void MitralModel::restore(System& s, const json& a) {
  VSPH_CHECK(a.contains("particles") && a.contains("time"), "not a mitral_structural checkpoint");
  VSPH_CHECK(a.at("particles").get<size_t>() == body_.size() &&
                 a.at("chords").get<size_t>() == chords_.size(),
             "checkpoint of " << a.at("particles") << " leaflet particles and " << a.at("chords")
                              << " chords; the particle input has " << body_.size() << " and "
                              << chords_.size());
  VSPH_CHECK(a.at("start_time").get<double>() == t0_ &&
                 a.at("pathology").get<std::string>() == opt_.pathology,
             "checkpoint of another start time or pathology than the case's");
  body_start(s, kLeaflets, body_.size(), true);
  copy_from_store(s);
  t_ = a.at("time").get<double>();
  remodels_ = remodels_logged_ = a.value("remodels", 0);
  thickness_ratio_ = a.at("remodel_thickness_ratio").get<std::array<double, 3>>();
  if (remodels_ == 0) return;
  // a remodelled valve: its reference shape, masses and chord lengths from the store
  const size_t l0 = body_start(s, kLeaflets, body_.size());
  const size_t c0 = body_start(s, kChordae, chords_.size());
  const ParticleStore& st = s.store;
  const double *X = st.real("reference_position"), *vol = st.real("volume"),
               *m = st.real("solid_mass"), *a0 = st.real("face_area"),
               *n0 = st.real("reference_normal"), *rest = st.real("rest_length");
  for (size_t c = 0; c < chords_.size(); ++c) chords_[c].rest_length = rest[c0 + c];
  if (opt_.chordae_contact) build_obstacles();
  for (size_t i = 0; i < body_.size(); ++i) {
    body_.volume[i] = vol[l0 + i];
    body_.mass[i] = m[l0 + i];
    body_.area0[i] = a0[l0 + i];
    body_.X[i] = get(X, l0 + i);
    body_.normal0[i] = get(n0, l0 + i);
  }
  build_reference(body_, model_.kernel);
  weigh_insertions();
  closest_ = a.at("closest_spacing").get<double>();
  state_.contact_cache = ContactCache{};
}

}  // namespace vsph::structure
