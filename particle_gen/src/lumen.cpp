#include "valvesph/particle_gen/lumen.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/particle_gen/cell_list.hpp"
#include "valvesph/particle_gen/diagnostics.hpp"
#include "valvesph/particle_gen/geometry.hpp"
#include "valvesph/particle_gen/lumen_caps.hpp"
#include "valvesph/particle_gen/surface_sampler.hpp"
#include "valvesph/particle_gen/wall_layers.hpp"

namespace vsph::pgen {

std::vector<Vec3> body_positions(const Body& b) {
  std::vector<Vec3> p(b.count);
  if (!b.has("position")) return {};
  const auto& f = b.at("position").real;
  for (size_t i = 0; i < b.count; ++i) p[i] = Vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
  return p;
}

namespace {

void filter_body(Body& b, const std::vector<bool>& keep) {
  size_t n = 0;
  for (bool k : keep) n += k;
  for (Field& f : b.fields) {
    const int c = f.components;
    size_t o = 0;
    for (size_t i = 0; i < b.count; ++i) {
      if (!keep[i]) continue;
      for (int d = 0; d < c; ++d) {
        if (f.integer)
          f.ints[o * c + d] = f.ints[i * c + d];
        else
          f.real[o * c + d] = f.real[i * c + d];
      }
      ++o;
    }
    if (f.integer)
      f.ints.resize(n * c);
    else
      f.real.resize(n * c);
  }
  b.count = n;
}

Body fluid_like(const std::string& name, const std::vector<Vec3>& p, const std::vector<int>& open,
                double dp, double rho, int flag) {
  Body b;
  b.name = name;
  b.kind = "fluid";
  b.count = p.size();
  b.fields.reserve(16);  // add() returns references into this vector
  auto& pos = b.add("position", 3, "m");
  b.add("velocity", 3, "m/s");
  auto& vol = b.add("volume", 1, "m^3");
  auto& mass = b.add("mass", 1, "kg");
  auto& den = b.add("density", 1, "kg/m^3");
  Field* oid = open.empty() ? nullptr : &b.add("opening_id", 1, "1", true);
  Field* flg = flag ? &b.add("flags", 1, "1", true) : nullptr;
  const double v = dp * dp * dp;
  for (size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < 3; ++d) pos.real[3 * i + d] = p[i][d];
    vol.real[i] = v;
    mass.real[i] = rho * v;
    den.real[i] = rho;
    if (oid) oid->ints[i] = open[i];
    if (flg) flg->ints[i] = flag;
  }
  b.attributes["density"] = rho;
  b.attributes["material"] = "blood";
  return b;
}

}  // namespace

size_t remove_near(Body& body, const std::vector<Vec3>& points, double distance) {
  if (points.empty() || body.count == 0) return 0;
  CellList cl(points, distance);
  const auto pos = body_positions(body);
  std::vector<bool> keep(body.count, true);
  size_t removed = 0;
  for (size_t i = 0; i < body.count; ++i)
    if (cl.nearest_distance(pos[i]) < distance) {
      keep[i] = false;
      ++removed;
    }
  if (removed) filter_body(body, keep);
  return removed;
}

NearWallSums near_wall_kernel_sums(const LumenParticles& lp, double h) {
  std::vector<Vec3> all;
  std::vector<double> vol;
  for (const Body* b : {&lp.fluid, &lp.inlet_buffer, &lp.outlet_buffer, &lp.wall}) {
    const auto p = body_positions(*b);
    all.insert(all.end(), p.begin(), p.end());
    if (b->count) vol.insert(vol.end(), b->at("volume").real.begin(), b->at("volume").real.end());
  }
  NearWallSums out;
  const CellList wcl(body_positions(lp.wall), 2 * h);
  for (const auto& p : body_positions(lp.fluid))
    if (wcl.nearest_distance(p) < 2 * h) out.at.push_back(p);
  out.sum = kernel_sums(out.at, all, vol, h);
  return out;
}

std::vector<Vec3> fluid_lattice(const SurfaceIndex& lumen, double dp) {
  const auto& pts = lumen.mesh().points;
  Vec3 lo = pts.front(), hi = pts.front();
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Cell-centred lattice on the bounding box: each point represents a dp^3 cube.
  const Vec3 o = lo + Vec3::Constant(0.5 * dp);
  const long nx = long(std::ceil((hi.x() - lo.x()) / dp)),
             ny = long(std::ceil((hi.y() - lo.y()) / dp)),
             nz = long(std::ceil((hi.z() - lo.z()) / dp));
  std::vector<std::vector<Vec3>> lines(size_t(ny) * nz);
  std::vector<char> odd(lines.size(), 0);
  // A tiny sideways shift keeps scan lines off mesh edges and vertices that sit on the lattice.
  const Vec3 jitter(0, 1.234567e-7 * dp, 2.345678e-7 * dp);
#pragma omp parallel for schedule(dynamic, 16)
  for (long l = 0; l < long(lines.size()); ++l) {
    const long j = l / nz, k = l % nz;
    const Vec3 start(o.x(), o.y() + j * dp, o.z() + k * dp);
    const std::vector<double> t = lumen.line_crossings(start + jitter, Vec3::UnitX());
    if (t.size() % 2) {
      odd[l] = 1;
      continue;
    }
    auto& out = lines[l];
    for (size_t q = 0; q + 1 < t.size(); q += 2) {
      const long i0 = std::max(0L, long(std::ceil(t[q] / dp))),
                 i1 = std::min(nx - 1, long(std::floor(t[q + 1] / dp)));
      for (long i = i0; i <= i1; ++i) out.emplace_back(start.x() + i * dp, start.y(), start.z());
    }
  }
  // Lines that graze the surface (odd crossing count): point-by-point inside test.
  for (long l = 0; l < long(lines.size()); ++l) {
    if (!odd[l]) continue;
    const long j = l / nz, k = l % nz;
    for (long i = 0; i < nx; ++i) {
      const Vec3 p(o.x() + i * dp, o.y() + j * dp, o.z() + k * dp);
      if (lumen.inside(p)) lines[l].push_back(p);
    }
  }
  std::vector<Vec3> out;
  size_t n = 0;
  for (const auto& l : lines) n += l.size();
  out.reserve(n);
  for (const auto& l : lines) out.insert(out.end(), l.begin(), l.end());
  return out;
}

RelaxStats relax_near_wall(std::vector<Vec3>& fluid, const std::vector<Vec3>& wall,
                           const std::vector<double>& wall_volume, const std::vector<Vec3>& buffers,
                           const SurfaceIndex& lumen, const RelaxOptions& o) {
  RelaxStats st;
  if (o.iterations <= 0 || fluid.empty() || wall.empty()) return st;
  const double dp = o.dp, h = o.h, v = dp * dp * dp;
  const double band = o.band > 0 ? o.band : 3 * h, reach = band + 2 * h;
  // Mobile: fluid within `band` of a wall particle; fluid and buffers within reach of the wall
  // (the mobile particles' neighbours) take part, fixed except the mobile ones.
  std::vector<uint32_t> mobile, local_of(fluid.size(), UINT32_MAX);
  std::vector<Vec3> all;
  std::vector<double> vol;
  std::vector<char> near_surface;
  {
    const CellList wcl(wall, reach, 2);
    std::vector<double> dw(fluid.size()), db(buffers.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < long(fluid.size()); ++i) dw[i] = wcl.nearest_distance(fluid[i]);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < long(buffers.size()); ++i) db[i] = wcl.nearest_distance(buffers[i]);
    for (size_t i = 0; i < fluid.size(); ++i) {
      if (dw[i] >= reach) continue;
      local_of[i] = uint32_t(all.size());
      if (dw[i] < band) {
        mobile.push_back(uint32_t(all.size()));
        near_surface.push_back(dw[i] < 3 * dp);
      }
      all.push_back(fluid[i]);
      vol.push_back(v);
    }
    all.insert(all.end(), wall.begin(), wall.end());
    vol.insert(vol.end(), wall_volume.begin(), wall_volume.end());
    for (size_t i = 0; i < buffers.size(); ++i)
      if (db[i] < reach) {
        all.push_back(buffers[i]);
        vol.push_back(v);
      }
  }
  st.mobile = mobile.size();
  if (mobile.empty()) return st;
  const double min_depth = 0.25 * dp, clip = 0.1 * dp;
  // Depth below the lumen surface of the mobile particles next to it: a lower bound `depth`
  // (exact right after a closest-point query, else reduced by each step taken since: the
  // signed distance is 1-Lipschitz), so that the surface is queried only when it may be close.
  std::vector<double> depth(mobile.size(), 0.0);
  std::vector<char> exact(mobile.size(), 0);
  std::vector<SurfaceHit> hit(mobile.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (long m = 0; m < long(mobile.size()); ++m)
    if (near_surface[m]) {
      hit[m] = lumen.closest(all[mobile[m]]);
      depth[m] = hit[m].distance;  // lattice particles are inside the lumen
      exact[m] = 1;
    }
  std::vector<Vec3> step(mobile.size());
  std::vector<double> slot_vol(all.size());
  const double alpha = WendlandC2(h).alpha, inv_h = 1 / h, dw_over_r = -5 * alpha / (h * h);
  for (int it = 0; it < o.iterations; ++it) {
    const CellList cl(all, 2 * h, 2);
    for (size_t q = 0; q < cl.size(); ++q) slot_vol[q] = vol[cl.slot_index(uint32_t(q))];
    double worst = 0;  // largest |Shepard sum - 1| of the mobile particles
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (long m = 0; m < long(mobile.size()); ++m) {
      const Vec3 x = all[mobile[m]];
      Vec3 g = Vec3::Zero();
      double sum = 0;
      // Wendland C2: dW/dr / r = -5 alpha (1 - q/2)^3 / h^2 (no division per pair).
      cl.for_slots(x, 2 * h, [&](uint32_t q, double d2) {
        const double hq = 0.5 * std::sqrt(d2) * inv_h, a = 1 - hq;
        sum += slot_vol[q] * a * a * a * a * (4 * hq + 1);
        if (d2 > 0) g += (slot_vol[q] * a * a * a) * (x - cl.slot_point(q));
      });
      worst = std::max(worst, std::abs(alpha * sum - 1));
      Vec3 d = -0.5 * h * h * dw_over_r * g;
      const double len = d.norm();
      if (len > clip) d *= clip / len;
      step[m] = d;
    }
    double moved = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : moved)
    for (long m = 0; m < long(mobile.size()); ++m) {
      const Vec3 x = all[mobile[m]], y = x + step[m];
      const double len = step[m].norm();
      if (near_surface[m]) {
        if (depth[m] - len >= min_depth) {  // surely inside and deep enough
          depth[m] -= len;
          exact[m] = 0;
        } else {
          // Keep the particle inside the lumen, at least dp / 4 from its surface.
          const SurfaceHit hy = lumen.closest(y, hit[m]);
          if (hy.distance < 2 * dp) {
            if ((hy.point - y).dot(o.orient * lumen.normal_at(hy)) <= 0) continue;  // outside
            // Too close to the surface: accept only moves that go deeper.
            if (hy.distance < min_depth) {
              const double dx = exact[m]                  ? depth[m]
                                : depth[m] >= hy.distance ? depth[m]
                                                          : lumen.closest(x, hit[m]).distance;
              if (hy.distance <= dx) continue;
            }
          }
          hit[m] = hy;
          depth[m] = hy.distance;
          exact[m] = 1;
        }
      }
      all[mobile[m]] = y;
      moved = std::max(moved, len);
    }
    st.iterations = it + 1;
    st.last_step = moved / dp;
    st.worst = worst;
    if (worst < o.tolerance) break;
  }
  for (size_t i = 0; i < fluid.size(); ++i)
    if (local_of[i] != UINT32_MAX) fluid[i] = all[local_of[i]];
  return st;
}

int wall_layer_count(int declared, double h, double dp) {
  return declared > 0 ? declared : int(std::ceil(2 * h / dp - 1e-9));
}

LumenParticles build_lumen(const TriMesh& mesh, const std::vector<Opening>& openings,
                           const LumenOptions& opt) {
  const double dp = opt.spacing;
  SurfaceIndex S(mesh);
  VSPH_CHECK(S.closed(), mesh.name << ": the lumen surface is not closed ("
                                   << S.border_loops().size() << " open borders)");
  LumenParticles L;
  const double vol = S.volume();
  const double orient = vol < 0 ? -1.0 : 1.0;  // make normals point out of the lumen
  L.lumen_volume = std::abs(vol);
  L.wall_layers = wall_layer_count(opt.wall_layers, opt.h, dp);
  VSPH_CHECK(L.wall_layers * dp >= 2 * opt.h * (1 - 1e-9),
             "particles.aorta.wall_layers: " << L.wall_layers << " layers of " << dp * 1e3
                                             << " mm are thinner than 2h = " << 2 * opt.h * 1e3
                                             << " mm");
  VSPH_CHECK(opt.buffer_layers * dp >= 2 * opt.h * (1 - 1e-9),
             "particles.aorta.buffer_layers: " << opt.buffer_layers << " layers of " << dp * 1e3
                                               << " mm are thinner than 2h = " << 2 * opt.h * 1e3
                                               << " mm");
  VSPH_CHECK(!openings.empty(), "landmarks.json: openings: the lumen needs at least one opening");

  // Each opening: enough particles across, and a plane that really cuts the lumen.
  for (size_t o = 0; o < openings.size(); ++o) {
    const Opening& op = openings[o];
    const std::string w = "landmarks.json: openings[" + std::to_string(o) + "] '" + op.name + "'";
    VSPH_CHECK(op.diameter / dp >= opt.min_across,
               w << ": spacing " << dp * 1e3 << " mm too coarse: " << op.diameter / dp
                 << " particles across its " << op.diameter * 1e3 << " mm diameter, minimum "
                 << opt.min_across << " (particles.min_particles_across)");
    const double dc = S.closest(op.centre).distance;
    VSPH_CHECK(dc <= std::max(2 * dp, 0.25 * op.diameter), w << ": plane does not cut " << mesh.name
                                                             << " (centre " << dc * 1e3
                                                             << " mm from the surface)");
    // Lumen just inside the plane and none just outside it (a few probe depths: caps of real
    // surfaces are not exactly flat).
    bool in = false, out = false;
    for (double s : {0.5 * dp, dp, 2 * dp, 0.1 * op.diameter, 0.2 * op.diameter}) {
      in = in || S.inside(op.centre - op.normal * s);
      out = out || !S.inside(op.centre + op.normal * s);
    }
    VSPH_CHECK(in && out, w << ": plane does not cut " << mesh.name
                            << " (no lumen inside the plane or the normal points into the lumen)");
  }

  // Cap triangles (the flat discs closing each opening) carry no wall particles.
  const LumenCaps caps = find_caps(S, openings, dp);
  const std::vector<bool>& wall_face = caps.wall_face;
  const std::vector<double>& beyond = caps.beyond;
  for (size_t o = 0; o < openings.size(); ++o)
    if (caps.mistagged[o])
      log::warn() << mesh.name << ": " << caps.mistagged[o] << " triangles tagged opening_id " << o
                  << " ('" << openings[o].name
                  << "') do not lie in its plane: treated as wall (cap: " << caps.faces[o]
                  << " triangles)";
  for (bool w : wall_face) L.cap_faces += !w;
  L.lumen_area = masked_area(S, &wall_face);

  // Fluid lattice and buffers.
  // Wall-clock and CPU seconds (all threads) per phase: the machine may be shared.
  auto t0 = std::chrono::steady_clock::now();
  std::clock_t c0 = std::clock();
  auto lap = [&t0, &c0](const char* what) {
    const auto t = std::chrono::steady_clock::now();
    const std::clock_t c = std::clock();
    log::info() << "particles: " << what << " " << std::chrono::duration<double>(t - t0).count()
                << " s (CPU " << double(c - c0) / CLOCKS_PER_SEC << " s)";
    t0 = t;
    c0 = c;
  };
  const std::vector<Vec3> lattice = fluid_lattice(S, dp);
  lap("fluid lattice");
  // Buffer of a lattice point: the opening whose plane it lies less than the buffer depth
  // behind (up to that opening's cap, which may reach past the plane), near the opening's disc;
  // `from_cap` is its depth behind the cap.
  const double depth = opt.buffer_layers * dp;
  auto buffer_of = [&](const Vec3& p, double& from_cap) {
    for (size_t o = 0; o < openings.size(); ++o) {
      const Opening& op = openings[o];
      const Vec3 r = p - op.centre;
      const double d = -r.dot(op.normal);  // depth into the lumen
      if (d >= -beyond[o] - 0.5 * dp && d < depth &&
          (r + d * op.normal).norm() < 0.5 * op.diameter + 2 * opt.h) {
        from_cap = d + beyond[o];
        return int(o);
      }
    }
    return -1;
  };
  // Wall: a regular distribution on the lumen surface, offset outwards layer by layer.
  // The wall surface alone (caps removed), so that normals at the opening rims stay those of
  // the vessel wall instead of tilting towards the cap.
  const TriMesh wall_mesh = submesh(mesh, wall_face);
  SurfaceIndex W(wall_mesh);
  SamplerOptions so;
  so.spacing = dp;
  so.iterations = opt.wall_iterations;
  so.samples_per_spacing = 2;
  const SurfaceSamples ss = sample_surface(W, so);
  lap("wall surface distribution");
  const WallLayers wl = offset_wall_layers(W, S, ss, orient, dp, L.wall_layers);
  const std::vector<Vec3>& kept_p = wl.position;
  const std::vector<double>& kept_v = wl.volume;
  L.wall = fixed_boundary_body("wall", kept_p, wl.normal, kept_v, opt.fluid_density);
  Body& w = L.wall;
  auto& lay = w.add("layer", 1, "1", true);
  auto& reg = w.add("region", 1, "1", true);
  const auto region = wall_mesh.cell_data.find("region");
  for (size_t i = 0; i < kept_p.size(); ++i) {
    lay.ints[i] = wl.layer[i];
    reg.ints[i] = region == wall_mesh.cell_data.end() ? kRegionNone : region->second[wl.face[i]];
  }
  // Near-wall relaxation of the fluid and of the buffers deeper than 2h behind their cap (the
  // open side of a cap has no particles to balance the ones near it: those stay fixed).
  std::vector<Vec3> pts = lattice;
  {
    std::vector<Vec3> move, hold;
    std::vector<size_t> moved_from;
    for (size_t i = 0; i < pts.size(); ++i) {
      double from_cap = 0;
      if (buffer_of(pts[i], from_cap) >= 0 && from_cap < 2 * opt.h) {
        hold.push_back(pts[i]);
      } else {
        moved_from.push_back(i);
        move.push_back(pts[i]);
      }
    }
    lap("wall layers");
    RelaxOptions ro;
    ro.dp = dp;
    ro.h = opt.h;
    ro.orient = orient;
    ro.iterations = opt.fluid_relaxation_iterations;
    ro.tolerance = opt.relaxation_tolerance;
    ro.band = opt.relaxation_band;
    const RelaxStats rs = relax_near_wall(move, kept_p, kept_v, hold, S, ro);
    for (size_t k = 0; k < move.size(); ++k) pts[moved_from[k]] = move[k];
    L.relaxation = rs;
    lap("near-wall relaxation");
    log::info() << "particles: relaxation moved " << rs.mobile << " fluid particles in "
                << rs.iterations << " steps (kernel sums within " << rs.worst
                << " of 1 before the last; its largest step " << rs.last_step << " dp)";
  }
  // Fluid and buffers from the final positions.
  std::vector<Vec3> fl, inb, outb;
  std::vector<int> in_id, out_id;
  for (const Vec3& p : pts) {
    double from_cap = 0;
    const int which = buffer_of(p, from_cap);
    if (which < 0) {
      fl.push_back(p);
    } else if (openings[which].kind == "inlet") {
      inb.push_back(p);
      in_id.push_back(which);
    } else {
      outb.push_back(p);
      out_id.push_back(which);
    }
  }
  L.fluid = fluid_like("fluid", fl, {}, dp, opt.fluid_density, 0);
  L.inlet_buffer = fluid_like("inlet_buffer", inb, in_id, dp, opt.fluid_density, kFlagInletBuffer);
  L.outlet_buffer =
      fluid_like("outlet_buffer", outb, out_id, dp, opt.fluid_density, kFlagOutletBuffer);
  L.inlet_buffer.attributes["depth"] = depth;
  L.outlet_buffer.attributes["depth"] = depth;
  w.attributes["layers"] = L.wall_layers;
  w.attributes["normal_convention"] = "unit lumen-surface normal pointing out of the lumen";
  w.attributes["offsets"] = "layer k lies (k + 1/2) dp outside the lumen surface";
  w.attributes["density"] = opt.fluid_density;
  return L;
}

}  // namespace vsph::pgen
