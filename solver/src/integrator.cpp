#include "valvesph/solver/integrator.hpp"

#include <algorithm>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/parallel.hpp"

namespace vsph::solver {

namespace {

std::string where(const System& s, size_t i) {
  std::ostringstream os;
  const int32_t* body = s.store.ints(ParticleStore::kBodyField);
  const double* x = s.store.real("position");
  os << "step " << s.step << ", t = " << s.time << " s: particle " << s.store.ints("id")[i]
     << " of body " << s.store.body(body[i]).name << " at (" << x[3 * i] << ", " << x[3 * i + 1]
     << ", " << x[3 * i + 2] << ") m";
  return os.str();
}

// Calls f(i, dynamics of i's body) for every particle, body by body, in parallel; `integrated`:
// only the bodies the scheme moves (Free) or whose density it integrates.
template <class F>
void for_each_particle(System& s, F&& f, bool integrated = false) {
  for (size_t b = 0; b < s.store.bodies().size(); ++b) {
    const BodyRange& br = s.store.body(static_cast<int>(b));
    const BodyDynamics& d = s.dynamics[b];
    if (integrated && d.motion != Motion::Free && !d.integrate_density) continue;
    parallel_for(br.begin, br.end, [&](size_t i) { f(i, d); });
  }
}

}  // namespace

Scheme scheme_from_string(const std::string& name) {
  if (name == "symplectic") return Scheme::Symplectic;
  VSPH_CHECK(name == "verlet",
             "time integration scheme '" << name << "' unknown (symplectic, verlet)");
  return Scheme::Verlet;
}

void TimeIntegrator::setup(System& s) {
  ParticleStore& st = s.store;
  st.add_real("position", 3, "m");
  st.add_real("velocity", 3, "m/s");
  st.add_real("density", 1, "kg/m^3");
  st.add_real("acceleration", 3, "m/s^2", {}, false);
  st.add_real("density_rate", 1, "kg/m^3/s", {}, false);
  st.add_real("position_n", 3, "m", {}, false);
  st.add_real("velocity_n", 3, "m/s", {}, false);
  st.add_real("density_n", 1, "kg/m^3", {}, false);
  if (!st.has("id")) {
    st.add_int("id", 1, "1", {}, false);
    int32_t* id = st.ints("id");
    for (size_t i = 0; i < st.size(); ++i) id[i] = static_cast<int32_t>(i);
    s.next_id = static_cast<int32_t>(st.size());
  }
  s.dynamics.resize(st.bodies().size());
  sorted_ = std::any_of(s.models.begin(), s.models.end(),
                        [](const auto& m) { return m->needs_neighbours(); });
  sort(s);  // groups the store by body so the models see valid ranges
  for (auto& m : s.models) m->setup(s);
  sort(s);
}

void TimeIntegrator::sort(System& s) {
  if (!sorted_) return;  // no model visits neighbours: the bodies keep their order
  size_t out = s.grid.sort(s.store);
  if (out != CellGrid::npos) throw BlowUp(where(s, out) + " left the domain");
}

void TimeIntegrator::evaluate(System& s) {
  sort(s);
  ParticleStore& st = s.store;
  std::fill_n(st.real("acceleration"), 3 * st.size(), 0.0);
  std::fill_n(st.real("density_rate"), st.size(), 0.0);
  for (auto& m : s.models) m->compute(s);
}

double TimeIntegrator::choose_dt(System& s, double dt_cap) const {
  double dt = control_.dt_fixed;
  if (dt <= 0.0) {
    dt = control_.dt_max;
    for (auto& m : s.models) dt = std::min(dt, m->max_dt(s));
    if (!(dt >= control_.dt_min))
      throw BlowUp("step " + std::to_string(s.step) + ", t = " + std::to_string(s.time) +
                   " s: time step " + std::to_string(dt) + " s below the minimum " +
                   std::to_string(control_.dt_min) + " s");
  }
  return std::min(dt, dt_cap);
}

void TimeIntegrator::step(System& s, double dt_cap) {
  for (auto& m : s.models) m->begin_step(s);
  s.eval_time = s.time;
  evaluate(s);
  const double dt = choose_dt(s, dt_cap);
  if (control_.scheme == Scheme::Verlet)
    verlet_step(s, dt);
  else
    symplectic_step(s, dt);
  finish_step(s, dt);
}

void TimeIntegrator::symplectic_step(System& s, double dt) {
  ParticleStore& st = s.store;
  // Predictor: half step from t^n with the rates at t^n (the copies of x^n, v^n, rho^n only for
  // the bodies the scheme integrates: only the corrector reads them).
  {
    double *x = st.real("position"), *v = st.real("velocity"), *r = st.real("density");
    double *x0 = st.real("position_n"), *v0 = st.real("velocity_n"), *r0 = st.real("density_n");
    const double *a = st.real("acceleration"), *dr = st.real("density_rate");
    for_each_particle(
        s,
        [&](size_t i, const BodyDynamics& d) {
          for (int k = 0; k < 3; ++k) {
            x0[3 * i + k] = x[3 * i + k];
            v0[3 * i + k] = v[3 * i + k];
          }
          r0[i] = r[i];
          if (d.motion == Motion::Free)
            for (int k = 0; k < 3; ++k) {
              x[3 * i + k] += 0.5 * dt * v[3 * i + k];
              v[3 * i + k] += 0.5 * dt * a[3 * i + k];
            }
          if (d.integrate_density) r[i] += 0.5 * dt * dr[i];
        },
        true);
  }
  for (auto& m : s.models) m->integrate(s, Update::HalfStep, dt);
  s.eval_time = s.time + 0.5 * dt;
  evaluate(s);
  // Corrector: full step from t^n with the rates at t^{n+1/2}.
  {
    double *x = st.real("position"), *v = st.real("velocity"), *r = st.real("density");
    const double *x0 = st.real("position_n"), *v0 = st.real("velocity_n"),
                 *r0 = st.real("density_n");
    const double *a = st.real("acceleration"), *dr = st.real("density_rate");
    for_each_particle(
        s,
        [&](size_t i, const BodyDynamics& d) {
          if (d.motion == Motion::Free)
            for (int k = 0; k < 3; ++k) {
              double vn = v0[3 * i + k] + dt * a[3 * i + k];
              x[3 * i + k] = x0[3 * i + k] + 0.5 * dt * (vn + v0[3 * i + k]);
              v[3 * i + k] = vn;
            }
          if (d.integrate_density) {
            // rho^{n+1} = rho^n (2 - eps) / (2 + eps), eps = -(drho/dt / rho^{n+1/2}) dt
            double eps = -dr[i] / r[i] * dt;
            r[i] = r0[i] * (2.0 - eps) / (2.0 + eps);
          }
        },
        true);
  }
  for (auto& m : s.models) m->integrate(s, Update::FullStep, dt);
}

// Verlet (Crespo et al. 2015, eqs. 22-24): v^{n+1} = v^{n-1} + 2 dt F^n, rho^{n+1} = rho^{n-1} +
// 2 dt D^n, r^{n+1} = r^n + dt v^n + dt^2 F^n / 2; every N-th step (and the first) the Euler
// form with v^n, rho^n and dt in place of v^{n-1}, rho^{n-1} and 2 dt. "velocity_n" and
// "density_n" hold v^{n-1} and rho^{n-1}; particles not integrated carry their current values
// there, so a buffer particle turning into fluid starts from its own state.
void TimeIntegrator::verlet_step(System& s, double dt) {
  ParticleStore& st = s.store;
  const int every = std::max(1, control_.verlet_euler_every);
  const bool euler = s.step % every == 0;
  double *x = st.real("position"), *v = st.real("velocity"), *r = st.real("density");
  double *v1 = st.real("velocity_n"), *r1 = st.real("density_n");
  const double *a = st.real("acceleration"), *dr = st.real("density_rate");
  for_each_particle(s, [&](size_t i, const BodyDynamics& d) {
    if (d.motion == Motion::Free)
      for (int k = 0; k < 3; ++k) {
        const size_t q = 3 * i + k;
        const double vn = v[q];
        x[q] += dt * vn + 0.5 * dt * dt * a[q];
        v[q] = (euler ? vn + dt * a[q] : v1[q] + 2.0 * dt * a[q]);
        v1[q] = vn;
      }
    else
      for (int k = 0; k < 3; ++k) v1[3 * i + k] = v[3 * i + k];
    const double rn = r[i];
    if (d.integrate_density) r[i] = euler ? rn + dt * dr[i] : r1[i] + 2.0 * dt * dr[i];
    r1[i] = rn;
  });
  for (auto& m : s.models) m->integrate(s, Update::VerletStep, dt);
}

void TimeIntegrator::finish_step(System& s, double dt) {
  ParticleStore& st = s.store;
  s.time += dt;
  s.dt = dt;
  ++s.step;
  for (auto& m : s.models) m->end_step(s);
  // NaN check on every moving or density-integrated particle.
  const double *x = st.real("position"), *v = st.real("velocity"), *r = st.real("density");
  const double bad = parallel_min(0, st.size(), 1e300, [&](size_t i) {
    double t =
        x[3 * i] + x[3 * i + 1] + x[3 * i + 2] + v[3 * i] + v[3 * i + 1] + v[3 * i + 2] + r[i];
    return std::isfinite(t) ? 1e300 : static_cast<double>(i);
  });
  if (bad < 1e300) throw BlowUp(where(s, static_cast<size_t>(bad)) + ": NaN or infinite state");
}

}  // namespace vsph::solver
