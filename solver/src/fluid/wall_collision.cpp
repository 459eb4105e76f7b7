#include "valvesph/solver/fluid/wall_collision.hpp"

#include <algorithm>
#include <vector>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"
#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::fluid {

void WallCollision::setup(System& s) {
  walls_ = leak_check_walls(s.store);
  if (bodies_) return;
  for (const auto& m : s.models)
    if (auto* f = dynamic_cast<const FluidModel*>(m.get())) bodies_ = f->fluid_mask();
  VSPH_CHECK(bodies_, "wall collision: no fluid model with fluid bodies before it");
}

void WallCollision::end_step(System& s) {
  if (!active()) return;
  const long n = collide(s);
  totals_.last_step_count = n;
  totals_.corrections += n;
  if (n > 0) ++totals_.steps_with;
}

long WallCollision::collide(System& s) {
  ParticleStore& st = s.store;
  double* x = st.real("position");
  double* v = st.real("velocity");
  double* v_prev = st.has("velocity_n") ? st.real("velocity_n") : nullptr;  // Verlet's v^{n-1}
  const double* normal = st.real("normal");
  const double limit = p_.limit * s.spacing;
  std::vector<double> depth(st.size(), 0.0);
  // The walls' positions for the neighbour search (walls do not move in this loop).
  SoaPositions xs;
  xs.assign(x, st.size());
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(bodies_ & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    parallel_for(br.begin, br.end, [&](size_t i) {
      const WallDistance wd = past_lumen_surface(s, xs, x + 3 * i, i, walls_);
      if (wd.wall == kNoWall || wd.distance <= limit) return;
      const double* nw = normal + 3 * wd.wall;
      const double* vw = v + 3 * wd.wall;
      // Back onto the limit along the wall normal (mitral SPH paper eq. 5: the approaching
      // normal relative velocity is cancelled; the tangential one is left to the viscous terms).
      const double back = wd.distance - limit;
      double un = 0.0, un_prev = 0.0;
      for (int k = 0; k < 3; ++k) {
        x[3 * i + k] -= back * nw[k];
        un += (v[3 * i + k] - vw[k]) * nw[k];
        if (v_prev) un_prev += (v_prev[3 * i + k] - vw[k]) * nw[k];
      }
      for (int k = 0; k < 3; ++k) {
        if (un > 0.0) v[3 * i + k] -= un * nw[k];
        if (v_prev && un_prev > 0.0) v_prev[3 * i + k] -= un_prev * nw[k];
      }
      depth[i] = back;
    });
  }
  long count = 0;
  for (double d : depth)
    if (d > 0.0) ++count, totals_.max_depth = std::max(totals_.max_depth, d);
  return count;
}

json WallCollision::state() const {
  return {{"corrections", totals_.corrections},
          {"steps_with", totals_.steps_with},
          {"max_depth", totals_.max_depth},
          {"last_step_count", totals_.last_step_count}};
}

void WallCollision::restore(const json& j) {
  totals_.corrections = j.value("corrections", 0L);
  totals_.steps_with = j.value("steps_with", 0L);
  totals_.max_depth = j.value("max_depth", 0.0);
  totals_.last_step_count = j.value("last_step_count", 0L);
}

void WallCollision::step_scalars(const System&, json& j) const {
  if (active()) j["wall_collisions"] = totals_.last_step_count;
}

void WallCollision::summarize(const System& s, json& summary, double) const {
  if (!active()) return;
  summary["wall_collision"] = {{"limit_dp", p_.limit},
                               {"corrections", totals_.corrections},
                               {"steps_with_corrections", totals_.steps_with},
                               {"max_depth_dp", totals_.max_depth / s.spacing}};
}

}  // namespace vsph::solver::fluid
