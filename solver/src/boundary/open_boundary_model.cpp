#include "valvesph/solver/boundary/open_boundary_model.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/core/units.hpp"
#include "valvesph/solver/boundary/ghost_extrapolation.hpp"
#include "valvesph/solver/inflow/waveform.hpp"
#include "valvesph/solver/integrator.hpp"
#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::boundary {

namespace {

std::vector<int> buffer_bodies(const std::vector<Opening>& openings) {
  std::vector<int> b;
  for (const Opening& o : openings)
    if (std::find(b.begin(), b.end(), o.body) == b.end()) b.push_back(o.body);
  return b;
}

double profile_at(const OpeningCondition& c, const Opening& op, const double* x) {
  return inflow::profile_factor(c.profile, op.lateral(x) / (0.5 * op.diameter));
}

// Normalised radius of the Womersley profile: r over the opening's equivalent radius.
double womersley_s(const Opening& op, const double* x) {
  return op.lateral(x) / std::sqrt(op.area / 3.14159265358979323846);
}

}  // namespace

void OpenBoundaryModel::setup(System& s) {
  ParticleStore& st = s.store;
  fluid_ = st.body_index(p_.fluid_body);
  VSPH_CHECK(fluid_ >= 0, "open boundaries: no body '" << p_.fluid_body << "'");
  openings_ = read_openings(st.attributes, "particles");
  VSPH_CHECK(!openings_.empty(),
             "open boundaries: the particles' root attribute 'openings' is missing or empty");
  VSPH_CHECK(st.has("opening_id"), "open boundaries: the buffer bodies have no opening_id field");
  const double h = s.kernel.h;
  cond_.clear();
  for (Opening& op : openings_) {
    const std::string body = op.kind == "inlet" ? "inlet_buffer" : "outlet_buffer";
    op.body = st.body_index(body);
    VSPH_CHECK(op.body >= 0, "open boundaries: opening '" << op.name << "' (" << op.kind
                                                          << ") but no body " << body);
    const json& a = st.body(op.body).attributes;
    VSPH_CHECK(a.contains("depth") && a["depth"].is_number(),
               "open boundaries: body " << body << " has no attribute 'depth' (buffer depth, m)");
    op.depth = a["depth"].get<double>();
    VSPH_CHECK(op.depth >= 2.0 * h * (1.0 - 1e-9),
               "open boundaries: body " << body << ": buffer depth " << op.depth * 1e3
                                        << " mm is shorter than the kernel support 2h = " << 2e3 * h
                                        << " mm");
    double hz = h;
    if (st.attributes.contains("smoothing_length") && st.attributes["smoothing_length"].is_number())
      hz = std::max(hz, st.attributes["smoothing_length"].get<double>());
    op.reach = 0.5 * op.diameter + 2.0 * hz + 0.5 * s.spacing;
    auto it = p_.conditions.find(op.name);
    VSPH_CHECK(it != p_.conditions.end(),
               "open boundaries: no condition given for opening '" << op.name << "'");
    const OpeningCondition& c = it->second;
    VSPH_CHECK(
        c.type != OpeningCondition::Type::Velocity || c.velocity,
        "open boundaries: opening '" << op.name << "': velocity condition without a waveform");
    const bool wom = c.type == OpeningCondition::Type::Velocity && c.profile == "womersley";
    VSPH_CHECK(!wom || (c.womersley && op.area > 0),
               "open boundaries: opening '" << op.name << "': womersley profile without its "
                                            << "harmonics or with area " << op.area);
    if (c.type == OpeningCondition::Type::Velocity && !wom) inflow::profile_factor(c.profile, 0.0);
    cond_.push_back(c);
    if (!wom) cond_.back().womersley.reset();
  }
  // Every buffer particle names an opening of its body; the profile's mean over each zone.
  const double* x = st.real("position");
  const int32_t* oid = st.ints("opening_id");
  std::vector<double> sum(openings_.size(), 0.0);
  std::vector<size_t> count(openings_.size(), 0);
  std::vector<std::vector<double>> radii(openings_.size());  // womersley zones' s values
  for (int b : buffer_bodies(openings_)) {
    const BodyRange& br = st.body(b);
    for (size_t i = br.begin; i < br.end; ++i) {
      const int32_t o = oid[i];
      VSPH_CHECK(o >= 0 && static_cast<size_t>(o) < openings_.size() &&
                     openings_[static_cast<size_t>(o)].body == b,
                 "particles: body " << br.name << ": particle " << i - br.begin
                                    << " has opening_id " << o << ", not an opening of that body");
      const size_t k = static_cast<size_t>(o);
      if (cond_[k].womersley)
        radii[k].push_back(womersley_s(openings_[k], x + 3 * i));
      else if (cond_[k].type == OpeningCondition::Type::Velocity)
        sum[k] += profile_at(cond_[k], openings_[k], x + 3 * i);
      ++count[k];
      // A zone may reach past its plane to an off-plane cap: particles there are kept.
      openings_[k].beyond = std::max(openings_[k].beyond, -openings_[k].depth_of(x + 3 * i));
    }
  }
  columns_.clear();
  for (size_t o = 0; o < openings_.size(); ++o) {
    std::vector<size_t> zone;
    const BodyRange& br = st.body(openings_[o].body);
    for (size_t i = br.begin; i < br.end; ++i)
      if (static_cast<size_t>(oid[i]) == o) zone.push_back(i);
    columns_.emplace_back(openings_[o], x, zone, s.spacing);
  }
  profile_norm_.assign(openings_.size(), 1.0);
  for (size_t o = 0; o < openings_.size(); ++o) {
    VSPH_CHECK(count[o] > 0,
               "particles: opening '" << openings_[o].name << "' has no buffer particles");
    if (cond_[o].womersley) {
      cond_[o].womersley->normalise(radii[o]);
    } else if (cond_[o].type == OpeningCondition::Type::Velocity) {
      VSPH_CHECK(sum[o] > 0.0, "open boundaries: opening '" << openings_[o].name
                                                            << "': profile is zero on every "
                                                               "buffer particle");
      profile_norm_[o] = sum[o] / static_cast<double>(count[o]);
    }
  }
  states_.assign(openings_.size(), OpeningState{});
  for (size_t o = 0; o < openings_.size(); ++o) {
    states_[o].particles = count[o];
    states_[o].pressure = imposed_pressure(o);
  }
}

void OpenBoundaryModel::begin_step(System& s) {
  // Buffer particles are moved and given their state here, not by the integrator (the fluid
  // model's setup declares them free fluid).
  for (int b : buffer_bodies(openings_)) s.body_dynamics(b) = {Motion::Fixed, false};
}

double OpenBoundaryModel::imposed_pressure(size_t o) const {
  const OpeningCondition& c = cond_[o];
  if (c.type == OpeningCondition::Type::Windkessel) return c.windkessel.pressure(states_[o].flow);
  return c.pressure;
}

void OpenBoundaryModel::compute(System& s) { impose(s); }

void OpenBoundaryModel::impose(System& s) {
  ParticleStore& st = s.store;
  const double* x = st.real("position");
  const double* m = st.real("mass");
  double* v = st.real("velocity");
  double* rho = st.real("density");
  const int32_t* oid = st.ints("opening_id");
  const BodyMask fm = body_bit(fluid_);
  const size_t no = openings_.size();
  std::vector<double> speed(no, 0.0), rho_imposed(no, p_.eos.rho0);
  for (size_t o = 0; o < no; ++o) {
    if (cond_[o].womersley)
      continue;
    else if (cond_[o].type == OpeningCondition::Type::Velocity)
      speed[o] = cond_[o].velocity(s.eval_time) / profile_norm_[o];
    else {
      rho_imposed[o] =  // SPH pressure: physical - reference + background
          p_.eos.density(imposed_pressure(o) - p_.reference_pressure + p_.eos.p0);
      // Below -B the equation of state has no density (a Windkessel driven by a runaway flow).
      if (!std::isfinite(rho_imposed[o]))
        throw BlowUp("step " + std::to_string(s.step) + ", t = " + std::to_string(s.time) +
                     " s: opening '" + openings_[o].name + "': imposed pressure " +
                     std::to_string(imposed_pressure(o) / units::kMmHg) + " mmHg (flow " +
                     std::to_string(states_[o].flow * 1e6) +
                     " mL/s) is below what the fluid's equation of state can hold");
    }
  }
  xs_.assign(x, st.size());
  std::vector<int8_t> order(st.size(), 2);
  for (int b : buffer_bodies(openings_)) {
    const BodyRange& br = st.body(b);
    parallel_for(
        br.begin, br.end,
        [&](size_t i) {
          const size_t o = static_cast<size_t>(oid[i]);
          const Opening& op = openings_[o];
          const double* xi = x + 3 * i;
          // Ghost node: the particle mirrored across the buffer-fluid interface into the fluid.
          const double back = 2.0 * (op.depth - op.depth_of(xi));
          double xg[3];
          for (int a = 0; a < 3; ++a) xg[a] = xi[a] - back * op.normal[static_cast<size_t>(a)];
          double val[3], grad[9];
          FitResult fr;
          if (cond_[o].type == OpeningCondition::Type::Velocity) {
            const double u = cond_[o].womersley
                                 ? cond_[o].womersley->velocity(womersley_s(op, xi), s.eval_time)
                                 : speed[o] * profile_at(cond_[o], op, xi);
            double vf[3], gv[9];
            fr = fit_linear_pair(s.grid, s.kernel, xs_, m, rho, fm, xg, rho, val, grad, v, vf, gv,
                                 p_.det_min)[0];
            if (fr.order >= 0) {
              extrapolate(xg, xi, 1, val, grad, rho + i);
              // The fluid's velocity into the lumen at the ghost node itself: extrapolated to the
              // particle, the near-interface velocity gradient fed back unstably.
              double uf = 0.0;
              for (int a = 0; a < 3; ++a) uf -= vf[a] * op.normal[static_cast<size_t>(a)];
              // Outgoing characteristic u - c0 rho'/rho0 carried from the fluid with u imposed
              // (Lastiwka, Basa & Quinlan 2009, IJNMF 61): rho = rho_f + rho0 (u - u_f) / c0, the
              // piston pressure that makes the fluid follow the imposed velocity either way.
              rho[i] += p_.eos.rho0 * (u - uf) / p_.eos.c0;
            }
            for (int a = 0; a < 3; ++a) v[3 * i + a] = -u * op.normal[static_cast<size_t>(a)];
          } else {
            rho[i] = rho_imposed[o];
            fr = fit_linear(s.grid, s.kernel, xs_, m, rho, fm, xg, v, 3, val, grad, p_.det_min);
            if (fr.order >= 0) {
              extrapolate(xg, xi, 3, val, grad, v + 3 * i);
              // The ghost node lies up to two buffer depths inside: in a branch 2-3 particles
              // across (2 mm aortic arch) the extrapolated gradient threw 4.7 m/s into a buffer
              // from fluid below 0.7 m/s; the outlet velocity stays within the fluid's own range.
              bound_to_neighbours(fr, 3, v + 3 * i);
            }
          }
          order[i] = static_cast<int8_t>(fr.order);
        },
        kParallelMinNeighbourLoop);  // fits visit neighbours: a zone of hundreds is worth it
  }
  for (OpeningState& os : states_) os.linear_fits = os.shepard_fits = os.empty_fits = 0;
  for (int b : buffer_bodies(openings_)) {
    const BodyRange& br = st.body(b);
    for (size_t i = br.begin; i < br.end; ++i) {
      OpeningState& os = states_[static_cast<size_t>(oid[i])];
      (order[i] == 1 ? os.linear_fits : order[i] == 0 ? os.shepard_fits : os.empty_fits)++;
    }
  }
}

void OpenBoundaryModel::measure(System& s) {
  const ParticleStore& st = s.store;
  const double* x = st.real("position");
  const double* v = st.real("velocity");
  const double* m = st.real("mass");
  const double* rho = st.real("density");
  const double* p = st.has("pressure") ? st.real("pressure") : nullptr;
  const int32_t* oid = st.ints("opening_id");
  std::vector<double> q(openings_.size(), 0.0), ps(openings_.size(), 0.0);
  std::vector<size_t> n(openings_.size(), 0);
  for (int b : buffer_bodies(openings_)) {
    const BodyRange& br = st.body(b);
    for (size_t i = br.begin; i < br.end; ++i) {
      const size_t o = static_cast<size_t>(oid[i]);
      const Opening& op = openings_[o];
      ps[o] += (p ? p[i] : p_.eos.pressure(rho[i])) - p_.eos.p0 + p_.reference_pressure;
      ++n[o];
      if (op.depth_of(x + 3 * i) < 0.0) continue;  // past the plane: outside the slab
      double vn = 0.0;
      for (int a = 0; a < 3; ++a) vn += v[3 * i + a] * op.normal[static_cast<size_t>(a)];
      // Mass flux through the slab averaged over its depth, as volume at rho0: sum m v.n /
      // (rho0 D) (the imposed inflow exactly, whatever the acoustic density change).
      q[o] += m[i] * vn / (p_.eos.rho0 * op.depth);
    }
  }
  for (size_t o = 0; o < openings_.size(); ++o) {
    states_[o].flow = q[o];
    states_[o].pressure = n[o] ? ps[o] / static_cast<double>(n[o]) : imposed_pressure(o);
    states_[o].particles = n[o];
  }
}

void OpenBoundaryModel::end_step(System& s) {
  ParticleStore& st = s.store;
  {
    double* x = st.real("position");
    const double* v = st.real("velocity");
    const int32_t* oid = st.ints("opening_id");
    const double dt = s.dt;
    // Each column of a zone moves as one, with its particles' mean normal velocity (they
    // differ where it is extrapolated): the spacing along a column is kept, so particles do not
    // bunch or open gaps inside a zone that refilling at the outer end could not close.
    std::vector<std::vector<double>> sum(openings_.size()), count(openings_.size());
    for (size_t o = 0; o < openings_.size(); ++o) {
      sum[o].assign(columns_[o].size(), 0.0);
      count[o].assign(columns_[o].size(), 0.0);
    }
    std::vector<long> col(st.size(), -1);
    for (int b : buffer_bodies(openings_)) {
      const BodyRange& br = st.body(b);
      for (size_t i = br.begin; i < br.end; ++i) {
        const size_t o = static_cast<size_t>(oid[i]);
        col[i] = columns_[o].column_of(x + 3 * i);
        if (col[i] < 0) continue;
        double vn = 0.0;
        for (int a = 0; a < 3; ++a)
          vn += v[3 * i + a] * openings_[o].normal[static_cast<size_t>(a)];
        sum[o][static_cast<size_t>(col[i])] += vn;
        count[o][static_cast<size_t>(col[i])] += 1.0;
      }
    }
    for (int b : buffer_bodies(openings_)) {
      const BodyRange& br = st.body(b);
      parallel_for(br.begin, br.end, [&](size_t i) {
        const size_t o = static_cast<size_t>(oid[i]);
        const Opening& op = openings_[o];
        double vn = 0.0;
        if (col[i] >= 0) {
          const size_t c = static_cast<size_t>(col[i]);
          vn = sum[o][c] / count[o][c];
        } else {
          for (int a = 0; a < 3; ++a) vn += v[3 * i + a] * op.normal[static_cast<size_t>(a)];
        }
        for (int a = 0; a < 3; ++a) x[3 * i + a] += dt * vn * op.normal[static_cast<size_t>(a)];
      });
    }
  }
  measure(s);
  for (size_t o = 0; o < openings_.size(); ++o)
    if (cond_[o].type == OpeningCondition::Type::Windkessel)
      cond_[o].windkessel.advance(states_[o].flow, s.dt);
  std::vector<TransferTally> tally;
  for (const OpeningState& os : states_) tally.push_back(os.tally);
  transfer_particles(s, openings_, columns_, fluid_, tally);
  for (size_t o = 0; o < openings_.size(); ++o) states_[o].tally = tally[o];
  s.grid.sort(st);  // body ranges valid again for output; a particle out of the box is
                    // reported by the integrator's next sort
  for (OpeningState& os : states_) os.particles = 0;
  const int32_t* oid = st.ints("opening_id");
  for (int b : buffer_bodies(openings_)) {
    const BodyRange& br = st.body(b);
    for (size_t i = br.begin; i < br.end; ++i) ++states_[static_cast<size_t>(oid[i])].particles;
  }
}

double OpenBoundaryModel::lumen_mass(const System& s) const {
  const ParticleStore& st = s.store;
  const double* x = st.real("position");
  const double* m = st.real("mass");
  const int32_t* oid = st.ints("opening_id");
  double sum = 0.0;
  const BodyRange& fr = st.body(fluid_);
  for (size_t i = fr.begin; i < fr.end; ++i) sum += m[i];
  for (int b : buffer_bodies(openings_)) {
    const BodyRange& br = st.body(b);
    for (size_t i = br.begin; i < br.end; ++i) {
      const Opening& op = openings_[static_cast<size_t>(oid[i])];
      sum += m[i] * std::clamp(op.depth_of(x + 3 * i) / op.depth, 0.0, 1.0);
    }
  }
  return sum;
}

void OpenBoundaryModel::step_scalars(const System& s, json& j) const {
  for (size_t o = 0; o < openings_.size(); ++o) {
    const Opening& op = openings_[o];
    j["flow_" + op.name] = op.kind == "inlet" ? -states_[o].flow : states_[o].flow;
    j["pressure_" + op.name] = states_[o].pressure;
  }
  j["lumen_mass"] = lumen_mass(s);
}

void OpenBoundaryModel::summarize(const System&, json& summary, double) const {
  json list = json::array();
  double total_out = 0.0;
  std::vector<double> vol;
  for (size_t o = 0; o < openings_.size(); ++o) {
    const TransferTally& t = states_[o].tally;
    const bool inlet = openings_[o].kind == "inlet";
    const double v = (inlet ? t.to_fluid - t.to_buffer : t.to_buffer - t.to_fluid) / p_.eos.rho0;
    vol.push_back(v);
    if (!inlet) total_out += v;
  }
  for (size_t o = 0; o < openings_.size(); ++o) {
    const Opening& op = openings_[o];
    const OpeningState& st = states_[o];
    json e{{"name", op.name},
           {"kind", op.kind},
           {"volume_ml", vol[o] * 1e6},
           {"particles_created", st.tally.n_created},
           {"particles_deleted", st.tally.n_deleted},
           {"particles_dropped", st.tally.n_dropped},
           {"final_flow_ml_s", (op.kind == "inlet" ? -st.flow : st.flow) * 1e6},
           {"final_pressure_mmhg", st.pressure / units::kMmHg}};
    if (op.kind == "outlet" && total_out > 0) e["outflow_share"] = vol[o] / total_out;
    list.push_back(e);
  }
  summary["openings"] = list;
}

json OpenBoundaryModel::state() const {
  json j = json::array();
  for (size_t o = 0; o < openings_.size(); ++o) {
    const TransferTally& t = states_[o].tally;
    j.push_back({{"name", openings_[o].name},
                 {"flow", states_[o].flow},
                 {"pressure", states_[o].pressure},
                 {"windkessel_pc", cond_[o].windkessel.pc},
                 {"tally",
                  {t.to_fluid, t.to_buffer, t.created, t.deleted, t.n_to_fluid, t.n_to_buffer,
                   t.n_created, t.n_deleted, t.dropped, t.n_dropped}}});
  }
  return {{"openings", j}};
}

void OpenBoundaryModel::restore(const json& j) {
  VSPH_CHECK(j.contains("openings") && j["openings"].size() == openings_.size(),
             "checkpoint: open boundaries: " << openings_.size() << " openings expected");
  for (size_t o = 0; o < openings_.size(); ++o) {
    const json& e = j["openings"][o];
    VSPH_CHECK(e["name"] == openings_[o].name, "checkpoint: open boundaries: opening "
                                                   << o << " is '" << e["name"].dump()
                                                   << "', expected '" << openings_[o].name << "'");
    states_[o].flow = e["flow"].get<double>();
    states_[o].pressure = e["pressure"].get<double>();
    cond_[o].windkessel.pc = e["windkessel_pc"].get<double>();
    const json& t = e["tally"];
    TransferTally& ta = states_[o].tally;
    ta.to_fluid = t[0], ta.to_buffer = t[1], ta.created = t[2], ta.deleted = t[3];
    ta.n_to_fluid = t[4], ta.n_to_buffer = t[5], ta.n_created = t[6], ta.n_deleted = t[7];
    if (t.size() >= 10) ta.dropped = t[8], ta.n_dropped = t[9];  // older checkpoints: none
  }
}

}  // namespace vsph::solver::boundary
