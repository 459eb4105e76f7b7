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

}  // namespace

void Symplectic::setup(System& s) {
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
  sort(s);  // groups the store by body so the models see valid ranges
  for (auto& m : s.models) m->setup(s);
  sort(s);
}

void Symplectic::sort(System& s) {
  size_t out = s.grid.sort(s.store);
  if (out != CellGrid::npos) throw BlowUp(where(s, out) + " left the domain");
}

void Symplectic::evaluate(System& s) {
  sort(s);
  ParticleStore& st = s.store;
  std::fill_n(st.real("acceleration"), 3 * st.size(), 0.0);
  std::fill_n(st.real("density_rate"), st.size(), 0.0);
  for (auto& m : s.models) m->compute(s);
}

void Symplectic::step(System& s) {
  for (auto& m : s.models) m->begin_step(s);
  s.eval_time = s.time;
  evaluate(s);
  double dt = control_.dt_fixed;
  if (dt <= 0.0) {
    dt = control_.dt_max;
    for (auto& m : s.models) dt = std::min(dt, m->max_dt(s));
    if (!(dt >= control_.dt_min))
      throw BlowUp("step " + std::to_string(s.step) + ", t = " + std::to_string(s.time) +
                   " s: time step " + std::to_string(dt) + " s below the minimum " +
                   std::to_string(control_.dt_min) + " s");
  }
  ParticleStore& st = s.store;
  const size_t nb = st.bodies().size();
  // Predictor: half step from t^n with the rates at t^n.
  {
    double *x = st.real("position"), *v = st.real("velocity"), *r = st.real("density");
    double *x0 = st.real("position_n"), *v0 = st.real("velocity_n"), *r0 = st.real("density_n");
    const double *a = st.real("acceleration"), *dr = st.real("density_rate");
    for (size_t b = 0; b < nb; ++b) {
      const BodyRange& br = st.body(static_cast<int>(b));
      const BodyDynamics& d = s.dynamics[b];
      parallel_for(br.begin, br.end, [&](size_t i) {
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
      });
    }
  }
  s.eval_time = s.time + 0.5 * dt;
  evaluate(s);
  // Corrector: full step from t^n with the rates at t^{n+1/2}.
  {
    double *x = st.real("position"), *v = st.real("velocity"), *r = st.real("density");
    const double *x0 = st.real("position_n"), *v0 = st.real("velocity_n"),
                 *r0 = st.real("density_n");
    const double *a = st.real("acceleration"), *dr = st.real("density_rate");
    for (size_t b = 0; b < nb; ++b) {
      const BodyRange& br = st.body(static_cast<int>(b));
      const BodyDynamics& d = s.dynamics[b];
      parallel_for(br.begin, br.end, [&](size_t i) {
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
      });
    }
  }
  s.time += dt;
  s.dt = dt;
  ++s.step;
  for (auto& m : s.models) m->end_step(s);
  // NaN check on every moving or density-integrated particle.
  const double *x = st.real("position"), *v = st.real("velocity"), *r = st.real("density");
  const double bad = parallel_min(0, st.size(), 1e300, [&](size_t i) {
    double t = x[3 * i] + x[3 * i + 1] + x[3 * i + 2] + v[3 * i] + v[3 * i + 1] + v[3 * i + 2] +
               r[i];
    return std::isfinite(t) ? 1e300 : static_cast<double>(i);
  });
  if (bad < 1e300) throw BlowUp(where(s, static_cast<size_t>(bad)) + ": NaN or infinite state");
}

}  // namespace vsph::solver
