#include "valvesph/solver/fluid/fluid_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "fluid_pairs.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/solver/integrator.hpp"
#include "valvesph/solver/neighbour_list.hpp"
#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::fluid {

namespace {
bool in(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

void FluidModel::setup(System& s) {
  ParticleStore& st = s.store;
  st.add_real("mass", 1, "kg");
  st.add_real("pressure", 1, "Pa");
  if (p_.terms.sps) st.add_real("sps_tau", 6, "m^2/s^2", {}, false);
  VSPH_CHECK(p_.wall_no_slip == "adami2012" || p_.wall_no_slip == "dbc",
             "wall_no_slip: unknown method '" << p_.wall_no_slip << "'");
  st.add_real("viscous_velocity", 3, "m/s", {}, false);
  st.add_real("laplacian_norm", 1, "1", {}, false);
  std::fill_n(st.real("laplacian_norm"), st.size(), 1.0);
  double* m = st.real("mass");
  double* rho = st.real("density");
  const double dp3 = s.spacing * s.spacing * s.spacing;
  fluid_mask_ = boundary_mask_ = 0;
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    const BodyRange& br = st.body(static_cast<int>(b));
    bool fl = in(p_.fluid_kinds, br.kind) || in(p_.fluid_kinds, br.name);
    bool bd = in(p_.boundary_kinds, br.kind);
    if (!fl && !bd) continue;
    (fl ? fluid_mask_ : boundary_mask_) |= body_bit(static_cast<int>(b));
    BodyDynamics& d = s.body_dynamics(static_cast<int>(b));
    if (fl) d.motion = Motion::Free;
    d.integrate_density = true;
    for (size_t i = br.begin; i < br.end; ++i) {
      if (!(rho[i] > 0.0)) rho[i] = p_.eos.rho0;
      if (!(m[i] > 0.0)) m[i] = p_.eos.rho0 * dp3;
    }
  }
  VSPH_CHECK(fluid_mask_ != 0, "fluid model: no body of kind fluid");
  VSPH_CHECK(s.spacing > 0.0, "fluid model: particle spacing not set");
  VSPH_CHECK(p_.wall_boundary == "dbc" || p_.wall_boundary == "mdbc",
             "wall_boundary: unknown method '" << p_.wall_boundary << "'");
  // mDBC walls: density set from the fluid at every evaluation, not integrated or clamped.
  mdbc_mask_ = p_.wall_boundary == "mdbc" ? mdbc_walls(st, boundary_mask_) : 0;
  for (size_t b = 0; b < st.bodies().size(); ++b)
    if (mdbc_mask_ & body_bit(static_cast<int>(b)))
      s.body_dynamics(static_cast<int>(b)).integrate_density = false;
  p_.sps.dl = s.spacing;
}

void FluidModel::update_pressure(System& s) {
  ParticleStore& st = s.store;
  const double* rho = st.real("density");
  double* p = st.real("pressure");
  const BodyMask all = fluid_mask_ | boundary_mask_;
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(all & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    parallel_for(br.begin, br.end, [&](size_t i) { p[i] = p_.eos.pressure(rho[i]); });
  }
}

namespace {

template <class T>
std::vector<T>& pack_buffer() {
  static thread_local std::vector<T> buf;
  return buf;
}

// Fills this thread's batch with the neighbours of i: exactly those of
// CellGrid::for_each_neighbour, in its order.
template <class T>
PairBatch<T>& gather_pairs(const CellGrid& g, const SoaPositions& xs, BodyMask mask, size_t i) {
  static thread_local PairBatch<T> b;
  const double r2max = g.radius() * g.radius();
  const double xi[3] = {xs.x[i], xs.y[i], xs.z[i]};
  gather_at(g, xs, mask, xi, static_cast<uint32_t>(i), b);
  b.pad(static_cast<uint32_t>(i), static_cast<T>(4.0 * r2max));  // q = 4: F = 0 exactly
  return b;
}

}  // namespace

// No-slip ghost velocity (Adami, Hu & Adams 2012, J. Comput. Phys. 231, eq. 23):
// u_w^visc = 2 u_w - sum_f u_f W_wf / sum_f W_wf; fluid particles keep their own velocity.
void FluidModel::update_wall_velocity(System& s) {
  ParticleStore& st = s.store;
  const double* v = st.real("velocity");
  double* vv = st.real("viscous_velocity");
  const bool adami = p_.wall_no_slip == "adami2012";
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    const BodyMask bit = body_bit(static_cast<int>(b));
    const BodyRange& br = st.body(static_cast<int>(b));
    const bool wall = (boundary_mask_ & bit) != 0;
    parallel_for(
        br.begin, br.end,
        [&](size_t i) {
          double u[3] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
          if (wall && adami) {
            double sw = 0, su[3] = {0, 0, 0};
            const PairBatch<double>& nl = gather_pairs<double>(s.grid, soa_, fluid_mask_, i);
            for (size_t k = 0; k < nl.n; ++k) {
              const double w = s.kernel.w(std::sqrt(nl.r2[k]));
              sw += w;
              for (int c = 0; c < 3; ++c) su[c] += w * v[3 * nl.j[k] + c];
            }
            if (sw > 0.0)
              for (int c = 0; c < 3; ++c) u[c] = 2.0 * u[c] - su[c] / sw;
          }
          for (int c = 0; c < 3; ++c) vv[3 * i + c] = u[c];
        },
        wall && adami ? kParallelMinNeighbourLoop : kParallelMin);
  }
}

void FluidModel::update_sps(System& s) {
  ParticleStore& st = s.store;
  const size_t n = st.size();
  std::vector<double> G(9 * n, 0.0);
  double* tau = st.real("sps_tau");
  std::fill_n(tau, 6 * n, 0.0);
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(fluid_mask_ & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    velocity_gradient(s.grid, s.kernel, soa_, st.real("viscous_velocity"), st.real("mass"),
                      st.real("density"), br.begin, br.end, fluid_mask_ | boundary_mask_, G.data());
    parallel_for(br.begin, br.end, [&](size_t i) {
      double nt;
      p_.sps.stress(G.data() + 9 * i, tau + 6 * i, &nt);
    });
  }
}

template <class T>
void FluidModel::interact(System& s) {
  ParticleStore& st = s.store;
  const double* v = st.real("velocity");
  const double* vvis = st.real("viscous_velocity");
  double* lnorm = st.real("laplacian_norm");
  const double* rho = st.real("density");
  const double* p = st.real("pressure");
  const double* m = st.real("mass");
  const double* tau = p_.terms.sps ? st.real("sps_tau") : nullptr;
  const int32_t* body = st.ints(ParticleStore::kBodyField);
  double* acc = st.real("acceleration");
  double* drho = st.real("density_rate");
  const double h = s.kernel.h;
  PairTerms<T> c;
  c.eta2 = static_cast<T>(0.01 * h * h);
  c.c0 = static_cast<T>(p_.eos.c0);
  // Wendland C2 gradient factor F(r) = cF (1 - q/2)^3, q = r/h < 2 (kernel.hpp), with the
  // constants hoisted out of the pair loop.
  c.inv_h = static_cast<T>(1.0 / h);
  c.cF = static_cast<T>(-5.0 * s.kernel.alpha / (h * h));
  c.tau = tau;
  setup_pair_terms(TermSetup{p_.terms, p_.eos, p_.viscosity, h, s.gravity}, c);
  const bool normalise = c.laminar && p_.laplacian_normalisation;
  const T dim = static_cast<T>(s.kernel.dim);
  const BodyMask fm = fluid_mask_, all = fluid_mask_ | boundary_mask_;
  long long pairs = 0;
  double vmax2 = 0.0, amax2 = 0.0;
  const size_t n = st.size();
  VSPH_CHECK(n < static_cast<size_t>(INT32_MAX) / kPack,
             "fluid model: " << n << " particles exceed the pair loop's 32-bit indices");
  std::vector<T>& pack = pack_buffer<T>();
  pack.resize(kPack * n);
  T* const pk = pack.data();
  c.pack = pk;
  parallel_for(0, n, [&](size_t j) {
    T* r = pk + kPack * j;
    const bool fl = (fm & body_bit(body[j])) != 0;
    for (int q = 0; q < 3; ++q) {
      r[kV + q] = static_cast<T>(v[3 * j + q]);
      r[kVvis + q] = static_cast<T>(fl ? v[3 * j + q] : vvis[3 * j + q]);
    }
    r[kRho] = static_cast<T>(rho[j]);
    r[kP] = static_cast<T>(p[j]);
    r[kM] = static_cast<T>(m[j]);
    r[kVol] = static_cast<T>(m[j] / rho[j]);
    r[kFluid] = fl ? T(1) : T(0);
    r[kPack - 1] = T(0);
  });
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    const BodyMask bit = body_bit(static_cast<int>(b));
    if (!(all & bit)) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    const bool fluid_i = (fm & bit) != 0;
    const bool moving = s.dynamics[b].motion != Motion::Fixed;  // Free or Driven
    // A fixed mDBC wall needs no pass: its density was set before the loop (mdbc_wall_density).
    if ((mdbc_mask_ & bit) && !moving) continue;
    // Fluid particles see everything; boundary particles see the fluid only.
    const BodyMask mask = fluid_i ? all : fm;
    const long b0 = static_cast<long>(br.begin), b1 = static_cast<long>(br.end);
    // Dynamic chunks (threads on shared cores take what they can): each particle's sums are its
    // own and the reductions (count, maxima) are exact, so results do not depend on the split.
#pragma omp parallel for schedule(dynamic, 512) reduction(+ : pairs) reduction(max : vmax2, amax2) \
    if (b1 - b0 >= 256)
    for (long ii = b0; ii < b1; ++ii) {
      const size_t i = static_cast<size_t>(ii);
      const T* r = pk + kPack * i;
      PairParticle<T> pi{r[kV], r[kV + 1], r[kV + 2], r[kRho], r[kP], T(1) / r[kRho], {}, fluid_i};
      if (tau && fluid_i)
        for (int q = 0; q < 6; ++q) pi.tau[q] = static_cast<T>(tau[6 * i + q]) * pi.inv_rho;
      const PairBatch<T>& nb = gather_pairs<T>(s.grid, soa_, mask, i);
      pairs += static_cast<long long>(nb.n);
      if (!fluid_i && !moving) {
        // Fixed boundary: density only (continuity, aortic FSI paper eq. 5).
        drho[i] += static_cast<double>(pi.rho * boundary_density_sums(c, pi, nb).dr);
        continue;
      }
      const PairSums<T> sum = pair_sums(c, pi, nb);
      T ax = sum.ax, ay = sum.ay, az = sum.az;
      // Second-moment normalisation of the viscous operator: in the continuum
      // -int F(r) r^2 dV = d, so the particle's discrete sum tr gives the factor that makes it
      // exact (fluid particles; boundary particles keep 1).
      T ln = static_cast<T>(lnorm[i]);
      if (normalise && fluid_i) {
        ln = (sum.tr > T(0.8) * dim && sum.tr < T(1.2) * dim) ? dim / sum.tr : T(1);
        lnorm[i] = static_cast<double>(ln);
      }
      ax += ln * sum.lx, ay += ln * sum.ly, az += ln * sum.lz;
      drho[i] += static_cast<double>(pi.rho * sum.dr + sum.dd);
      acc[3 * i] += static_cast<double>(ax) + (fluid_i ? s.gravity[0] : 0.0);
      acc[3 * i + 1] += static_cast<double>(ay) + (fluid_i ? s.gravity[1] : 0.0);
      acc[3 * i + 2] += static_cast<double>(az) + (fluid_i ? s.gravity[2] : 0.0);
      if (fluid_i) {
        const double* vi = v + 3 * i;
        vmax2 = std::max(vmax2, vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]);
        // Only accelerations the integrator applies limit the step: buffer particles are
        // moved by the open boundaries (Motion::Fixed), and a wall-side buffer particle's
        // unused pair force took the 2 mm arch's step from 27 us to 2 us.
        if (moving) {
          const double* ai = acc + 3 * i;
          amax2 = std::max(amax2, ai[0] * ai[0] + ai[1] * ai[1] + ai[2] * ai[2]);
        }
      }
    }
  }
  stats_.vmax = std::sqrt(vmax2);
  stats_.amax = std::sqrt(amax2);
  stats_.pairs = pairs;
}

void FluidModel::compute(System& s) {
  soa_.assign(s.store.real("position"), s.store.size());
  if (mdbc_mask_) mdbc_stats_ = mdbc_wall_density(s, fluid_mask_, mdbc_mask_, p_.eos.rho0);
  update_pressure(s);
  if (p_.terms.laminar || p_.terms.sps) update_wall_velocity(s);
  if (p_.terms.sps) update_sps(s);
  if (p_.single_precision)
    interact<float>(s);
  else
    interact<double>(s);
}

double FluidModel::max_dt(const System& s) const {
  const double h = s.kernel.h;
  double dt = p_.cfl * std::min(cfl_dt(h, p_.eos.c0, stats_.vmax), force_dt(h, stats_.amax));
  return std::min(dt, viscous_dt(h, p_.viscosity / p_.eos.rho0));
}

void FluidModel::end_step(System& s) {
  vmax_run_ = std::max(vmax_run_, stats_.vmax);
  ParticleStore& st = s.store;
  double* rho = st.real("density");
  const double lo = p_.density_band[0] * p_.eos.rho0, hi = p_.density_band[1] * p_.eos.rho0;
  const int32_t* id = st.ints("id");
  // The first particle of the body out of [low, high], as a blow-up.
  auto check_band = [&](const BodyRange& br, double low, double high, const char* what,
                        const char* hint) {
    double bad = parallel_min(br.begin, br.end, 1e300, [&](size_t i) {
      return (rho[i] >= low && rho[i] <= high) ? 1e300 : static_cast<double>(i);
    });
    if (bad >= 1e300) return;
    const size_t i = static_cast<size_t>(bad);
    const double* x = st.real("position") + 3 * i;
    throw BlowUp("step " + std::to_string(s.step) + ", t = " + std::to_string(s.time) +
                 " s: " + what + "particle " + std::to_string(id[i]) + " of body " + br.name +
                 " at (" + std::to_string(x[0] * 1e3) + ", " + std::to_string(x[1] * 1e3) + ", " +
                 std::to_string(x[2] * 1e3) + ") mm has density " + std::to_string(rho[i]) +
                 " kg/m^3, outside [" + std::to_string(low) + ", " + std::to_string(high) + "]" +
                 hint);
  };
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    const BodyMask bit = body_bit(static_cast<int>(b));
    const BodyRange& br = st.body(static_cast<int>(b));
    if (mdbc_mask_ & bit) {
      continue;  // mDBC walls are not clamped (English et al. 2022)
    } else if (boundary_mask_ & bit) {
      // Dynamic boundary particles never go below rho0, so they cannot attract fluid; above
      // wall_density_max their pressure shoots the fluid off the wall, so that is a blow-up.
      parallel_for(br.begin, br.end, [&](size_t i) { rho[i] = std::max(rho[i], p_.eos.rho0); });
      if (p_.wall_density_max > 0.0)
        check_band(br, p_.eos.rho0, p_.wall_density_max * p_.eos.rho0, "boundary ",
                   br.kind != "boundary"
                       ? ""
                       : " (a wall compressed without bound, as next to outlet buffers in oblique"
                         " branches: solver.fluid.wall_boundary mdbc takes the wall density from"
                         " the fluid)");
    } else if (fluid_mask_ & bit) {
      check_band(br, lo, hi, "", "");
    }
  }
}

void FluidModel::summarize(const System&, json& summary, double) const {
  summary["sound_speed_m_s"] = p_.eos.c0;
  summary["max_speed_reached_m_s"] = vmax_run_;
  if (p_.max_speed > 0.0 && vmax_run_ > p_.max_speed)
    log::warn() << "fluid speed reached " << vmax_run_ << " m/s, above solver.fluid.max_speed "
                << p_.max_speed << " m/s: c0 = " << p_.eos.c0 << " m/s is less than "
                << p_.eos.c0 / vmax_run_ << " x the flow speed (density errors grow as Mach^2); "
                << "raise max_speed";
  // mDBC walls at the last evaluation: first-order fits, Shepard fallbacks, no fluid near.
  if (mdbc_mask_)
    summary["mdbc_walls"] = {
        {"linear", mdbc_stats_.linear}, {"shepard", mdbc_stats_.shepard}, {"dry", mdbc_stats_.dry}};
}

}  // namespace vsph::solver::fluid
