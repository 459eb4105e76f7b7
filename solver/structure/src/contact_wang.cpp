#include "valvesph/structure/contact_wang.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "valvesph/core/check.hpp"
#include "valvesph/core/point_grid.hpp"
#include "valvesph/solver/parallel.hpp"
#include "valvesph/structure/surface_normals.hpp"

namespace vsph::structure {
namespace {

using Pair = ContactCache::InRange;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Seo & Min (2006) average normal n = (n_i - n_k)/|n_i - n_k|; the line of centres where a
// particle has no surface normal or the two normals do not face each other.
Vec3 average_normal(const Vec3& ni, const Vec3& nk, const Vec3& xik) {
  const Vec3 line = xik.norm() > 0.0 ? Vec3(xik.normalized()) : Vec3::UnitZ();
  if (ni.isZero() || nk.isZero()) {
    const Vec3& one = ni.isZero() ? nk : ni;
    if (one.isZero()) return line;
    const Vec3 m = ni.isZero() ? Vec3(-nk) : ni;
    return m.dot(line) > 0.0 ? m : line;
  }
  const Vec3 d = ni - nk;
  if (d.norm() < 0.5) return line;  // normals nearly parallel: not facing surfaces
  return d.normalized();
}

// Mitral SPH paper eq. (6): tangential part limited to mu |v_n| (Coulomb)
Vec3 coulomb_tangential(const Vec3& vt, double vn, double mu) {
  const double len = vt.norm();
  const double cap = mu * std::abs(vn);
  return len <= cap ? vt : Vec3(vt * (cap / len));
}

}  // namespace

namespace {

double max_displacement(const std::vector<Vec3>& x, const std::vector<Vec3>& x0) {
  return std::sqrt(solver::parallel_max(0, x.size(), 0.0,
                                        [&](size_t i) { return (x[i] - x0[i]).squaredNorm(); }));
}

// Every pair that may come within the contact distance before the next search: within
// distance + skin now, and allowed to touch (bodies, self contact, reference exclusion).
void search_candidates(const SolidBody& body, const ContactSettings& s, const ContactObstacles* obs,
                       const std::vector<int32_t>* obstacle_anchor, ContactCache& c) {
  const size_t n = body.size();
  const double radius = s.distance + c.skin, ex2 = s.exclusion * s.exclusion;
  PointGrid grid(body.x, radius);
  c.body.clear();
  c.obstacle.clear();
  if (s.between_bodies || s.self_contact) {
    // one list per particle, kept between searches instead of 25 k lists allocated per search
    auto& per = c.scratch.per_particle;
    per.resize(n);
    for (auto& p : per) p.clear();
#pragma omp parallel for schedule(dynamic, 256)
    for (long i = 0; i < long(n); ++i) {
      grid.for_each_within(
          body.x[i], radius,
          [&](int32_t k) {
            const bool same = body.body_id[i] == body.body_id[k];
            if (same ? !s.self_contact : !s.between_bodies) return;
            if (body.bond[i] == body.bond[k] && (body.X[i] - body.X[k]).squaredNorm() < ex2)
              return;  // reference neighbours interact through the stress, not by contact
            per[i].push_back({int32_t(i), k});
          },
          int32_t(i));  // k > i only: each pair once
    }
    for (const auto& p : per) c.body.insert(c.body.end(), p.begin(), p.end());
  }
  if (obs)
    for (size_t o = 0; o < obs->size(); ++o)
      grid.for_each_within(obs->x[o], radius, [&](int32_t i) {
        if (obstacle_anchor && (body.X[i] - body.X[(*obstacle_anchor)[o]]).squaredNorm() < ex2)
          return;
        c.obstacle.push_back({i, int32_t(o)});
      });
  c.x0 = body.x;
  c.o0 = obs ? obs->x : std::vector<Vec3>{};
  ++c.searches;
}

// Position-based projection of the non-penetration constraint (Mueller et al. 2007, J. Vis.
// Commun. Image Represent. 18:109, eq. 9-10: corrections inverse to the masses, along the
// constraint gradient, here the line of centres): the ideal plastic collision only stops the
// approach, so an overlap that slipped in stays; this moves each pair closer than d_min back
// towards it, velocities untouched. A particle's share is 1 / its pair count (Jacobi), so
// several partners do not overshoot. Pairs with a chord point are left to the impulses.
void push_apart(SolidBody& body, double d_min, const std::vector<Pair>& pairs,
                const std::vector<int32_t>& count, const std::vector<int32_t>& touched,
                std::vector<Vec3>& dx, ContactStats& stats) {
  for (const int32_t i : touched) dx[i].setZero();
  for (const Pair& p : pairs) {
    if (p.k < 0) continue;
    const Vec3 xik = body.x[p.k] - body.x[p.i];
    const double d = xik.norm();
    if (d >= d_min || (body.fixed[p.i] && body.fixed[p.k])) continue;
    ++stats.pushed;
    const Vec3 u = d > 0.0 ? Vec3(xik / d) : p.n;
    const double wi = body.fixed[p.i] ? 0.0 : 1.0 / body.mass[p.i];
    const double wk = body.fixed[p.k] ? 0.0 : 1.0 / body.mass[p.k];
    const double share = (d_min - d) / (wi + wk);
    dx[p.i] -= share * wi / double(count[p.i]) * u;
    dx[p.k] += share * wk / double(count[p.k]) * u;
  }
  for (const int32_t i : touched) body.x[i] += dx[i];
}

}  // namespace

ContactStats apply_contact(SolidBody& body, const ContactSettings& s, double dt,
                           std::vector<int32_t>& contact, std::vector<double>& pressure,
                           ContactObstacles* obs, const std::vector<int32_t>* obstacle_anchor,
                           ContactCache* cache) {
  VSPH_CHECK(s.distance > 0.0, "contact distance must be > 0, got " << s.distance);
  const size_t n = body.size();
  contact.assign(n, 0);
  pressure.assign(n, 0.0);
  ContactStats stats;
  if (obs) obs->impulse.assign(obs->size(), Vec3::Zero());

  ContactCache fresh;
  ContactCache& c = cache ? *cache : fresh;
  const size_t no = obs ? obs->size() : 0;
  const auto t0 = std::chrono::steady_clock::now();
  const bool stale =
      c.searches == 0 || c.x0.size() != n || c.o0.size() != no || c.skin != (cache ? s.skin : 0.0);
  c.skin = cache ? s.skin : 0.0;
  const double moved = stale ? 0.0 : max_displacement(body.x, c.x0);
  const double omoved = stale || !obs ? 0.0 : max_displacement(obs->x, c.o0);
  if (stale || 2.0 * moved > c.skin || moved + omoved > c.skin)
    search_candidates(body, s, obs, obstacle_anchor, c);
  const auto t1 = std::chrono::steady_clock::now();
  stats.search_seconds = std::chrono::duration<double>(t1 - t0).count();

  // the pairs within the contact distance now, with their average normals
  const double r2 = s.distance * s.distance;
  ContactCache::Scratch& w = c.scratch;
  std::vector<Pair>& pairs = w.pairs;
  pairs.clear();
  for (const auto& [i, k] : c.body)
    if ((body.x[k] - body.x[i]).squaredNorm() < r2)
      pairs.push_back({i, k,
                       average_normal(current_normal(body, i), current_normal(body, k),
                                      body.x[k] - body.x[i])});
  for (const auto& [i, o] : c.obstacle)
    if ((body.x[i] - obs->x[o]).squaredNorm() < r2)
      pairs.push_back(
          {i, -o - 1,
           average_normal(current_normal(body, i), Vec3::Zero(), obs->x[o] - body.x[i])});
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.i != b.i ? a.i < b.i : a.k < b.k; });
  stats.pairs = pairs.size();

  // contact counts; `touched` lists the body particles in some pair (the only ones whose
  // velocity changes, so the sweeps below visit them, not the whole body)
  std::vector<int32_t>&count = w.count, &ocount = w.ocount, &touched = w.touched;
  count.assign(n, 0);
  ocount.assign(no, 0);
  touched.clear();
  for (const Pair& p : pairs) {
    if (count[p.i]++ == 0) touched.push_back(p.i);
    contact[p.i] = 1;
    if (p.k >= 0) {
      if (count[p.k]++ == 0) touched.push_back(p.k);
      contact[p.k] = 1;
    } else {
      ++ocount[-p.k - 1];
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  auto mass_of = [&](int32_t k) {
    if (k >= 0) return body.fixed[k] ? inf : body.mass[k];
    return obs->mass[-k - 1];
  };
  auto area_of = [&](int32_t i) {
    return body.area0[i] > 0.0 ? body.area0[i] : std::cbrt(body.volume[i] * body.volume[i]);
  };
  std::vector<Vec3>&dv = w.dv, &odv = w.odv;
  dv.resize(n);  // entries of untouched particles are never read
  odv.resize(no);
  for (int it = 0; it < std::max(1, s.iterations) && !pairs.empty(); ++it) {
    for (const int32_t i : touched) dv[i].setZero();
    std::fill(odv.begin(), odv.end(), Vec3::Zero());
    size_t active = 0;
    for (const Pair& p : pairs) {
      const Vec3 vk = p.k >= 0 ? body.v[p.k] : obs->v[-p.k - 1];
      const Vec3 vik = body.v[p.i] - vk;
      const double vn = vik.dot(p.n);
      if (vn <= 0.0) continue;  // separating or resting: ideal plastic, no bounce
      ++active;
      const double mi = mass_of(p.i), mk = mass_of(p.k);
      if (std::isinf(mi) && std::isinf(mk)) continue;
      const int ck = p.k >= 0 ? count[p.k] : ocount[-p.k - 1];
      const double wt = 1.0 / double(std::max(count[p.i], ck));
      // Mitral SPH paper eq. (5): f_ik = zeta_m (v_n + v_t)/dt, here as the impulse of the
      // ideal plastic collision of the two masses (reduced mass), shared among contacts
      const Vec3 vnv = vn * p.n;
      const Vec3 dvrel = wt * (vnv + coulomb_tangential(vik - vnv, vn, s.friction));
      const double mu_red = std::isinf(mi) ? mk : std::isinf(mk) ? mi : mi * mk / (mi + mk);
      const Vec3 J = mu_red * dvrel;  // impulse on k (towards k); -J on i
      if (!std::isinf(mi)) dv[p.i] -= J / mi;
      if (p.k >= 0) {
        if (!std::isinf(mk)) dv[p.k] += J / mk;
      } else {
        odv[-p.k - 1] += J / mk;
        obs->impulse[-p.k - 1] += J;
      }
      const double jn = std::abs(J.dot(p.n));
      pressure[p.i] += jn / dt / area_of(p.i);
      if (p.k >= 0) pressure[p.k] += jn / dt / area_of(p.k);
      stats.max_impulse = std::max(stats.max_impulse, J.norm());
    }
    if (it == 0) stats.active = active;
    if (active == 0) break;
    for (const int32_t i : touched) body.v[i] += dv[i];
    if (obs)
      for (size_t o = 0; o < obs->size(); ++o) obs->v[o] += odv[o];
  }
  if (s.floor > 0.0) push_apart(body, s.distance * s.floor, pairs, count, touched, dv, stats);
  stats.impulse_seconds = seconds_since(t1);
  return stats;
}

}  // namespace vsph::structure
