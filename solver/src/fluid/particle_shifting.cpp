#include "valvesph/solver/fluid/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/neighbour_list.hpp"
#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::fluid {

void ParticleShifting::setup(System& s) {
  body_ = s.store.body_index("fluid");
  VSPH_CHECK(body_ >= 0, "particle shifting: no body 'fluid'");
  for (const auto& m : s.models)
    if (auto* f = dynamic_cast<const FluidModel*>(m.get()))
      support_ = f->fluid_mask() | f->boundary_mask();
  VSPH_CHECK(support_, "particle shifting: no fluid model before it");
}

std::vector<double> ParticleShifting::concentration_gradient(const System& s) const {
  const ParticleStore& st = s.store;
  const double* x = st.real("position");
  const double* m = st.real("mass");
  const double* rho = st.real("density");
  const BodyRange& br = st.body(body_);
  std::vector<double> g(3 * (br.end - br.begin), 0.0);
  SoaPositions xs;  // for the vectorised neighbour search
  xs.assign(x, st.size());
  parallel_for(
      br.begin, br.end,
      [&](size_t i) {
        double gc[3] = {0.0, 0.0, 0.0};
        NeighbourList<double>& nl = thread_neighbour_list<double>();
        gather_at(s.grid, xs, support_, x + 3 * i, static_cast<uint32_t>(i), nl);
        // grad C_i = sum_j V_j grad W_ij (Lind et al. 2012, eq. 12): the factors first, in a
        // loop without dependences (vectorised), then the sums in the neighbours' order.
        static thread_local std::vector<double> f;
        if (f.size() < nl.n) f.resize(nl.n);
        const WendlandC2 kr = s.kernel;  // a local: the stores below cannot alias it
        const uint32_t* J = nl.j.data();
        const double* R2 = nl.r2.data();
        double* F = f.data();
#pragma GCC ivdep  // the stores do not alias the loads (separate arrays)
        for (size_t k = 0; k < nl.n; ++k) {
          const uint32_t j = J[k];
          F[k] = kr.grad_factor(std::sqrt(R2[k])) * m[j] / rho[j];
        }
        for (size_t k = 0; k < nl.n; ++k)
          gc[0] += f[k] * nl.dx[k], gc[1] += f[k] * nl.dy[k], gc[2] += f[k] * nl.dz[k];
        for (int k = 0; k < 3; ++k) g[3 * (i - br.begin) + k] = gc[k];
      },
      kParallelMinNeighbourLoop);
  return g;
}

double ParticleShifting::shift(System& s, double dt) {
  const std::vector<double> g = concentration_gradient(s);
  ParticleStore& st = s.store;
  double* x = st.real("position");
  const double* v = st.real("velocity");
  const BodyRange& br = st.body(body_);
  const double ah = p_.coefficient * s.kernel.h;
  double largest = 0.0;
  for (size_t i = br.begin; i < br.end; ++i) {
    const double* vi = v + 3 * i;
    // dr_i = -A h |u_i| dt grad C_i (Skillen et al. 2013, eq. 19)
    const double d = ah * std::sqrt(vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]) * dt;
    double len2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double dr = -d * g[3 * (i - br.begin) + k];
      x[3 * i + k] += dr;
      len2 += dr * dr;
    }
    largest = std::max(largest, std::sqrt(len2));
  }
  return largest;
}

void ParticleShifting::end_step(System& s) {
  totals_.last_max = shift(s, s.dt);
  totals_.max_shift = std::max(totals_.max_shift, totals_.last_max);
}

json ParticleShifting::state() const {
  return {{"max_shift", totals_.max_shift}, {"last_max", totals_.last_max}};
}

void ParticleShifting::restore(const json& j) {
  totals_.max_shift = j.value("max_shift", 0.0);
  totals_.last_max = j.value("last_max", 0.0);
}

void ParticleShifting::summarize(const System& s, json& summary, double) const {
  summary["particle_shifting"] = {{"coefficient", p_.coefficient},
                                  {"max_shift_dp", totals_.max_shift / s.spacing}};
}

}  // namespace vsph::solver::fluid
