#include "valvesph/solver/fluid/wall_leak.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/integrator.hpp"
#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::fluid {

namespace {

bool carries(const ParticleStore& st, const std::string& field, const std::string& body) {
  if (!st.has(field)) return false;
  const auto& b = st.info(field).bodies;
  return b.empty() || std::find(b.begin(), b.end(), body) != b.end();
}

}  // namespace

BodyMask leak_check_walls(const ParticleStore& st) {
  BodyMask m = 0;
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    const BodyRange& br = st.body(static_cast<int>(b));
    if (br.kind == "boundary" && carries(st, "normal", br.name) && carries(st, "layer", br.name))
      m |= body_bit(static_cast<int>(b));
  }
  return m;
}

WallDistance past_lumen_surface(const System& s, const SoaPositions& xs, const double* xi,
                                size_t self, BodyMask walls) {
  const ParticleStore& st = s.store;
  const double* x = st.real("position");
  double best = s.grid.radius() * s.grid.radius();
  WallDistance r;
  NeighbourList<double>& nl = thread_neighbour_list<double>();
  gather_at(s.grid, xs, walls, xi, self == kNoWall ? kNoSelf : static_cast<uint32_t>(self), nl);
  for (size_t k = 0; k < nl.n; ++k) {
    const size_t j = nl.j[k];
    if (nl.r2[k] < best || (nl.r2[k] == best && j < r.wall)) best = nl.r2[k], r.wall = j;
  }
  if (r.wall == kNoWall) return r;
  const double* nw = st.real("normal") + 3 * r.wall;
  const double* xw = x + 3 * r.wall;
  // Past the lumen surface: layer k lies (k + 1/2) dp out along n (docs/contracts.md).
  r.distance = (st.ints("layer")[r.wall] + 0.5) * s.spacing;
  for (int k = 0; k < 3; ++k) r.distance += (xi[k] - xw[k]) * nw[k];
  return r;
}

WallLeakReport find_wall_leaks(const System& s, BodyMask fluid, BodyMask walls,
                               const WallLeakParams& p) {
  WallLeakReport rep;
  if (!walls || !fluid) return rep;
  const ParticleStore& st = s.store;
  const double* x = st.real("position");
  const double dp = s.spacing, r2max = s.grid.radius() * s.grid.radius();
  const size_t n = st.size();
  std::vector<double> dist(n, 0.0);
  std::vector<size_t> nearest(n, kNoWall);
  SoaPositions xs;  // for the vectorised neighbour search
  xs.assign(x, n);
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(fluid & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    rep.checked += br.end - br.begin;
    parallel_for(br.begin, br.end, [&](size_t i) {
      const double* xi = x + 3 * i;
      const WallDistance wd = past_lumen_surface(s, xs, xi, i, walls);
      if (wd.wall != kNoWall) {
        dist[i] = wd.distance;
        nearest[i] = wd.wall;
        return;
      }
      // No wall within the support: is any fluid particle (stops at the first found)?
      bool alone = true;
      s.grid.for_each_run(
          xi, fluid, [&](uint32_t j0, uint32_t j1, double px, double py, double pz) {
            for (uint32_t j = j0; j < j1 && alone; ++j) {
              const double dx = px - x[3 * j], dy = py - x[3 * j + 1], dz = pz - x[3 * j + 2];
              if (j != i && dx * dx + dy * dy + dz * dz < r2max) alone = false;
            }
          });
      dist[i] = alone ? std::numeric_limits<double>::infinity()
                      : -std::numeric_limits<double>::infinity();
    });
  }
  // Serial reduction in index order (deterministic): count, worst, margin.
  const double limit = p.tolerance * dp;
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(fluid & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    for (size_t i = br.begin; i < br.end; ++i) {
      const bool isolated = dist[i] == std::numeric_limits<double>::infinity();
      if (nearest[i] != kNoWall) rep.max_distance = std::max(rep.max_distance, dist[i]);
      const bool leak = isolated ? p.isolated_is_leak : dist[i] > limit;
      if (!leak) continue;
      ++rep.leaked;
      if (isolated) ++rep.isolated;
      if (rep.worst.index == kNoWall || dist[i] > rep.worst.distance)
        rep.worst = {i, nearest[i], dist[i]};
    }
  }
  return rep;
}

std::string describe_leak(const System& s, const WallLeakReport& r, const WallLeakParams& p) {
  const ParticleStore& st = s.store;
  const int32_t* body = st.ints(ParticleStore::kBodyField);
  const int32_t* id = st.ints("id");
  const double* x = st.real("position");
  const size_t i = r.worst.index;
  std::ostringstream os;
  os << "step " << s.step << ", t = " << s.time << " s: particle " << id[i] << " of body "
     << st.body(body[i]).name << " at (" << x[3 * i] << ", " << x[3 * i + 1] << ", " << x[3 * i + 2]
     << ") m ";
  if (r.worst.wall == kNoWall) {
    os << "has no wall or fluid particle within the kernel support (escaped the lumen)";
  } else {
    const size_t w = r.worst.wall;
    os << "leaked through the wall: " << r.worst.distance * 1e3 << " mm ("
       << r.worst.distance / s.spacing << " dp) past the lumen surface, nearest wall particle "
       << id[w] << " of body " << st.body(body[w]).name << " (layer " << st.ints("layer")[w];
    const std::string& wb = st.body(body[w]).name;
    if (carries(st, "region", wb) && st.info("region").integer && st.info("region").components == 1)
      os << ", region " << st.ints("region")[w];
    os << ")";
  }
  os << "; " << r.leaked << " fluid particle" << (r.leaked == 1 ? "" : "s") << " leaked (tolerance "
     << p.tolerance << " dp past the lumen surface)";
  return os.str();
}

void WallLeakCheck::setup(System& s) {
  const FluidModel* fm = nullptr;
  for (const auto& m : s.models)
    if (auto* f = dynamic_cast<const FluidModel*>(m.get())) fm = f;
  VSPH_CHECK(fm, "wall leak check: no fluid model before it");
  VSPH_CHECK(p_.interval >= 1, "wall leak check: interval " << p_.interval << " must be >= 1");
  fluid_ = fm->fluid_mask();
  walls_ = leak_check_walls(s.store);
  if (!active()) log::info() << "wall-leak check off: no boundary body carries normal and layer";
}

void WallLeakCheck::step_scalars(const System&, json& j) const {
  if (active()) j["leaked_particles"] = last_.leaked;
}

void WallLeakCheck::summarize(const System& s, json& summary, double wall_s) const {
  json j{{"mode", p_.stop ? "stop" : "warn"}, {"active", active()}};
  if (active()) {
    const Totals& t = totals_;
    auto or_null = [](bool ok, double v) { return ok ? json(v) : json(nullptr); };
    j["interval_steps"] = p_.interval;
    j["tolerance_dp"] = p_.leak.tolerance;
    j["checks"] = t.checks;
    j["leaked_at_end"] = last_.leaked;
    j["max_leaked"] = t.max_leaked;
    j["first_leak_step"] = t.first_leak_step >= 0 ? json(t.first_leak_step) : json(nullptr);
    j["first_leak_time_s"] = or_null(t.first_leak_step >= 0, t.first_leak_time);
    // The margin: the furthest any fluid particle lay past the lumen surface (inside: < 0).
    j["max_distance_past_surface_dp"] =
        or_null(std::isfinite(t.max_distance), t.max_distance / s.spacing);
    j["seconds_per_check"] = or_null(t.timed_checks > 0, t.seconds / std::max(1L, t.timed_checks));
    j["share_of_run_time"] = or_null(wall_s > 0, t.seconds / std::max(wall_s, 1e-12));
  }
  summary["wall_leak"] = j;
  if (totals_.max_leaked > 0)
    log::warn() << "wall leak: up to " << totals_.max_leaked
                << " fluid particles past the wall (first at step " << totals_.first_leak_step
                << ", t = " << totals_.first_leak_time << " s); " << last_.leaked
                << " at the last check";
}

void WallLeakCheck::end_step(System& s) {
  if (s.step % p_.interval == 0) check(s);
}

const WallLeakReport& WallLeakCheck::check(System& s) {
  if (!active() || s.step == last_step_) return last_;
  const auto t0 = std::chrono::steady_clock::now();
  last_ = find_wall_leaks(s, fluid_, walls_, p_.leak);
  last_step_ = s.step;
  Totals& t = totals_;
  ++t.checks;
  t.max_distance = std::max(t.max_distance, last_.max_distance);
  t.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++t.timed_checks;
  if (last_.leaked == 0) return last_;
  if (t.first_leak_step < 0) t.first_leak_step = s.step, t.first_leak_time = s.time;
  const size_t before = t.max_leaked;
  t.max_leaked = std::max(t.max_leaked, last_.leaked);
  const std::string msg = describe_leak(s, last_, p_.leak);
  if (p_.stop) throw BlowUp(msg);
  // Warn mode: a line at the first leak and whenever the count exceeds twice the highest seen.
  if (last_.leaked > 2 * before) log::warn() << "wall leak: " << msg;
  return last_;
}

json WallLeakCheck::state() const {
  // The clock time is left out: checkpoints stay identical between identical runs.
  return {{"checks", totals_.checks},
          {"max_leaked", totals_.max_leaked},
          {"first_leak_step", totals_.first_leak_step},
          {"first_leak_time", totals_.first_leak_time},
          {"max_distance",
           std::isfinite(totals_.max_distance) ? json(totals_.max_distance) : json(nullptr)}};
}

void WallLeakCheck::restore(const json& j) {
  totals_.checks = j.value("checks", 0L);
  totals_.max_leaked = j.value("max_leaked", size_t{0});
  totals_.first_leak_step = j.value("first_leak_step", -1L);
  totals_.first_leak_time = j.value("first_leak_time", 0.0);
  const json& md = j.contains("max_distance") ? j["max_distance"] : json(nullptr);
  totals_.max_distance =
      md.is_number() ? md.get<double>() : -std::numeric_limits<double>::infinity();
}

}  // namespace vsph::solver::fluid
