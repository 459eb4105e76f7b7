#include "valvesph/particle_gen/particles_stage.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/particle_gen/cell_list.hpp"
#include "valvesph/particle_gen/chordae.hpp"
#include "valvesph/particle_gen/diagnostics.hpp"
#include "valvesph/particle_gen/geometry.hpp"
#include "valvesph/particle_gen/leaflets.hpp"
#include "valvesph/particle_gen/lumen.hpp"
#include "valvesph/particle_gen/mechanical_valve.hpp"
#include "valvesph/particle_gen/memory_estimate.hpp"
#include "valvesph/particle_gen/native_aortic.hpp"
#include "valvesph/particle_gen/schema.hpp"
#include "valvesph/particle_gen/sewing_cuff.hpp"

namespace vsph::pgen {

namespace {

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
double mm(double m) { return m * 1e3; }

struct Common {
  double dp, h, dc;
  int min_across;
};

json leaflet_summary(const LeafletSet& s) {
  double rep = 0, vol = 0, tvol = 0;
  for (size_t c = 0; c < s.columns(); ++c) {
    rep += s.area[c];
    vol += s.area[c] * s.thickness[c];
  }
  tvol = vol;
  return {{"columns", s.columns()},
          {"particles", s.columns() * s.layers},
          {"represented_area_mm2", rep * 1e6},
          {"surface_area_mm2", s.surface_area * 1e6},
          {"volume_mm3", tvol * 1e9}};
}

LeafletOptions leaflet_options(const Config& lc, const Common& c) {
  LeafletOptions o;
  o.spacing = c.dp;
  o.layers = int(lc.integer("layers"));
  o.thickness = lc.si("thickness_mm");
  o.edge_band = lc.has("edge_band_mm") ? lc.si("edge_band_mm") : c.dp;
  o.iterations = int(lc.integer("relaxation_iterations"));
  o.min_across = c.min_across;
  return o;
}

void mitral(const SegmentationInputs& in, const Config& cfg, const Common& c, ParticleSet& set,
            json& summary) {
  const Landmarks& L = in.landmarks;
  const std::string lf = L.file.string();
  VSPH_CHECK(in.anterior, in.dir.string() << "/structures/anterior_leaflet.vtp: missing");
  VSPH_CHECK(in.posterior, in.dir.string() << "/structures/posterior_leaflet.vtp: missing");
  VSPH_CHECK(L.valve_axis, lf << ": valve_axis: required for the mitral leaflets");
  VSPH_CHECK(L.annulus.size() >= 3,
             lf << ": annulus: required (>= 3 points) to find the annulus-attached particles");
  const Config lc = cfg.section("leaflets");
  const Config cc = cfg.section("chordae");
  const int nchords = int(cc.integer("count"));
  const int nstrut = int(cc.integer("strut_anterior") + cc.integer("strut_posterior"));
  if (nchords + nstrut > 0) {
    VSPH_CHECK(L.tip_anterolateral, lf << ": papillary_tips.anterolateral: missing (chordae need "
                                          "a papillary tip on each side; particles.chordae.count = "
                                       << nchords << ")");
    VSPH_CHECK(L.tip_posteromedial, lf << ": papillary_tips.posteromedial: missing (chordae need "
                                          "a papillary tip on each side; particles.chordae.count = "
                                       << nchords << ")");
  }
  PolylineIndex annulus({L.annulus}, true);
  std::vector<LeafletSet> sets;
  const bool segmented = lc.string("thickness_source") == "segmented";
  for (int id = 0; id < 2; ++id) {
    const TriMesh& m = id == 0 ? *in.anterior : *in.posterior;
    const auto& fe = id == 0 ? L.free_edge_anterior : L.free_edge_posterior;
    LeafletOptions o = leaflet_options(lc, c);
    const char* key = id == 0 ? "anterior_thickness_mm" : "posterior_thickness_mm";
    if (lc.has(key)) o.thickness = lc.si(key);
    if (segmented) o.thickness = -1;
    o.ventricle_dir = *L.valve_axis;
    auto free_edge = std::make_shared<PolylineIndex>(std::vector<std::vector<Vec3>>{fe}, false);
    const double tol = std::max(2 * c.dp, 1e-3);
    // Border points near the annulus ring are attached, near the free-edge landmark free;
    // the commissural side borders are neither (without a free-edge landmark they are free).
    o.classify = [&annulus, free_edge, tol](const Vec3& q) {
      const double da = annulus.distance(q);
      if (da <= tol && (free_edge->empty() || da <= free_edge->distance(q)))
        return int(kFlagFixed | kFlagAnnulus);
      if (free_edge->empty() || free_edge->distance(q) <= tol) return int(kFlagFreeEdge);
      return 0;
    };
    sets.push_back(build_leaflet(m, id, o));
  }
  // Posterior columns too close to the anterior leaflet go (coaptation, commissures).
  const size_t posterior_columns = sets[1].columns();
  const size_t trimmed = trim_columns(sets[1], sets[0].positions(), c.dc);
  const double trimmed_fraction = posterior_columns ? double(trimmed) / posterior_columns : 0.0;
  // Clean labels lose a coaptation rim (shared 008: 154 of 3718 columns, 4.1 %); a tenth or
  // more (the segmentation's near_other_fraction warning) means the leaflet labels overlap or
  // a mid-surface crosses the other leaflet (008's network prediction: about half).
  if (trimmed_fraction > 0.10)
    log::warn() << "particles: " << trimmed << " of " << posterior_columns
                << " posterior leaflet columns (" << std::round(1000 * trimmed_fraction) / 10
                << " %) lie within the contact distance " << mm(c.dc)
                << " mm of the anterior leaflet and were dropped (over 10 %: the leaflet labels "
                   "overlap or a mid-surface crosses the other leaflet; check the "
                   "segmentation's near_other_fraction and the labels there)";
  else if (trimmed)
    log::info() << "particles: " << trimmed << " of " << posterior_columns
                << " posterior columns within the contact distance " << mm(c.dc)
                << " mm of the anterior leaflet removed";
  std::vector<size_t> offsets;
  Body leaf = leaflets_body(sets, lc.si("density"), &offsets);
  json ls = json::object();
  for (const auto& s : sets) {
    ls[s.name] = leaflet_summary(s);
    size_t fixed = 0, free = 0;
    for (int f : s.flags) {
      fixed += (f & kFlagAnnulus) != 0;
      free += (f & kFlagFreeEdge) != 0;
    }
    VSPH_CHECK(fixed > 0, s.name << ": no particle within "
                                 << mm(lc.has("edge_band_mm") ? lc.si("edge_band_mm") : c.dp)
                                 << " mm of an annulus border (check landmarks annulus)");
    ls[s.name]["annulus_columns"] = fixed;
    ls[s.name]["free_edge_columns"] = free;
  }
  ls["posterior_columns_trimmed"] = trimmed;
  ls["posterior_columns_trimmed_fraction"] = trimmed_fraction;
  ls["min_distance_anterior_posterior_mm"] =
      mm(smallest_distance(sets[0].positions(), sets[1].positions(), 4 * c.dp));
  summary["leaflets"] = ls;

  if (nchords + nstrut > 0) {
    ChordOptions co;
    co.count = nchords;
    co.strut_anterior = int(cc.integer("strut_anterior"));
    co.strut_posterior = int(cc.integer("strut_posterior"));
    co.strut_position = cc.number("strut_position");
    if (cc.has("stiffness")) co.stiffness = cc.si("stiffness");
    co.young_modulus = cc.si("young_modulus");
    co.diameter = cc.si("diameter_mm");
    co.slack = cc.number("slack");
    co.rest_length_factor = cc.number("rest_length_factor");
    co.particles = cc.boolean("particles");
    co.density = cc.si("density");
    co.contact_distance = c.dc;
    co.axis = *L.valve_axis;
    co.tips[0] = *L.tip_anterolateral;
    co.tips[1] = *L.tip_posteromedial;
    if (L.phase == "closed")
      log::warn() << "particles: landmarks phase is closed: chord rest lengths are systolic "
                     "distances x rest_length_factor, not end-diastolic";
    const auto lpos = body_positions(leaf);
    Chordae ch = build_chordae(sets, offsets, lpos, co);
    auto& fl = leaf.at("flags").ints;
    for (size_t a : ch.anchors) fl[a] |= kFlagChordAnchor;
    json cs{{"count", ch.springs.count}};
    json by_region = json::object();
    const auto& rg = ch.springs.at("region").ints;
    for (int r : rg) by_region[region_name(r)] = by_region.value(region_name(r), 0) + 1;
    cs["by_region"] = by_region;
    // The structure solver takes rest_length as L0 of eq. 7 (meant: end-diastolic distance).
    ch.springs.attributes["rest_length_phase"] = L.phase.empty() ? "unknown" : L.phase;
    cs["rest_length_phase"] = ch.springs.attributes["rest_length_phase"];
    const auto& L0 = ch.springs.at("rest_length").real;
    if (!L0.empty()) {
      cs["rest_length_mm_min"] = mm(*std::min_element(L0.begin(), L0.end()));
      cs["rest_length_mm_max"] = mm(*std::max_element(L0.begin(), L0.end()));
    }
    set.bodies.push_back(std::move(leaf));
    set.bodies.push_back(std::move(ch.springs));
    if (ch.chain) {
      cs["chain_particles"] = ch.chain->count;
      cs["min_distance_chain_leaflets_mm"] =
          mm(smallest_distance(body_positions(*ch.chain), lpos, 4 * c.dp));
      set.bodies.push_back(std::move(*ch.chain));
    }
    summary["chordae"] = cs;
  } else {
    set.bodies.push_back(std::move(leaf));
  }
  set.attributes["valve_axis"] = vec(*L.valve_axis);
  if (L.annulus_centre) set.attributes["annulus_centre"] = vec(*L.annulus_centre);
  if (L.tip_anterolateral && L.tip_posteromedial)
    set.attributes["papillary_tips"] = {vec(*L.tip_anterolateral), vec(*L.tip_posteromedial)};
}

const Opening& inlet_of(const Landmarks& L) {
  for (const auto& o : L.openings)
    if (o.kind == "inlet") return o;
  VSPH_FAIL(L.file.string() << ": openings: no inlet for the aortic valve");
}

void aorta(const SegmentationInputs& in, const Config& cfg, const Common& c, const Case* kase,
           ParticleSet& set, json& summary) {
  const Landmarks& L = in.landmarks;
  VSPH_CHECK(in.lumen, in.dir.string() << "/structures/lumen.vtp: missing");
  const Config ac = cfg.section("aorta");
  LumenOptions lo;
  lo.spacing = c.dp;
  lo.h = c.h;
  lo.wall_layers = int(ac.integer("wall_layers"));
  lo.buffer_layers = int(ac.integer("buffer_layers"));
  lo.fluid_density = ac.si("fluid_density");
  lo.wall_iterations = int(ac.integer("wall_relaxation_iterations"));
  lo.min_across = c.min_across;
  lo.fluid_relaxation_iterations = int(ac.integer("fluid_relaxation_iterations"));
  lo.relaxation_tolerance = ac.number("fluid_relaxation_tolerance");
  LumenParticles lp = build_lumen(*in.lumen, L.openings, lo);
  json s{{"lumen_volume_mm3", lp.lumen_volume * 1e9},
         {"lumen_wall_area_mm2", lp.lumen_area * 1e6},
         {"wall_layers", lp.wall_layers},
         {"fluid_relaxation",
          {{"particles", lp.relaxation.mobile},
           {"steps", lp.relaxation.iterations},
           {"kernel_sum_deviation", lp.relaxation.worst}}},
         {"buffer_depth_mm", mm(lo.buffer_layers * c.dp)}};

  const Config vc = cfg.section("aortic_valve");
  const std::string kind = vc.string("kind");
  std::vector<Vec3> solid;  // valve particles the fluid must clear
  if (kind != "none") {
    const Opening& inlet = inlet_of(L);
    const Vec3 flow = -inlet.normal;
    SurfaceIndex lumen(*in.lumen);
    if (kind == "mechanical") {
      const Config mc = vc.section("mechanical");
      MechanicalValveOptions mo;
      mo.spacing = c.dp;
      mo.layers = int(mc.integer("layers"));
      mo.diameter = mc.si("diameter_mm");
      mo.housing_height = mc.si("housing_height_mm");
      mo.housing_thickness = mc.si("housing_thickness_mm");
      mo.leaflet_thickness = mc.si("leaflet_thickness_mm");
      mo.hinge_offset = mc.number("hinge_offset");
      mo.clearance = mc.si("clearance_mm");
      mo.closed_angle = mc.si("closed_angle_deg");
      mo.open_angle = mc.si("open_angle_deg");
      if (mc.has("initial_angle_deg")) mo.initial_angle = mc.si("initial_angle_deg");
      mo.density = mc.si("density");
      const double off = vc.has("inlet_offset_mm")
                             ? vc.si("inlet_offset_mm")
                             : lo.buffer_layers * c.dp + 2 * c.h + 0.5 * mo.housing_height;
      mo.centre = inlet.centre + flow * off;
      mo.axis = flow;
      const Vec3 e0 = flow.unitOrthogonal();
      const double a = mc.si("hinge_orientation_deg");
      mo.hinge_dir = std::cos(a) * e0 + std::sin(a) * flow.cross(e0);
      VSPH_CHECK(mo.diameter <= inlet.diameter + c.dp,
                 "particles.aortic_valve.mechanical.diameter_mm: "
                     << mm(mo.diameter) << " mm does not fit inlet '" << inlet.name << "' ("
                     << mm(inlet.diameter) << " mm)");
      VSPH_CHECK(lumen.inside(mo.centre), "particles.aortic_valve.inlet_offset_mm: valve centre "
                                              << mm(off) << " mm from inlet '" << inlet.name
                                              << "' lies outside the lumen");
      MechanicalValve mv = build_mechanical_valve(mo);
      solid = body_positions(mv.body);
      if (mc.boolean("sewing_cuff")) {
        Body cuff = build_sewing_cuff(lumen, mo, lo.fluid_density);
        const auto cp = body_positions(cuff);
        solid.insert(solid.end(), cp.begin(), cp.end());
        s["sewing_cuff"] = {{"particles", cuff.count}};
        if (cuff.count) set.bodies.push_back(std::move(cuff));
      } else if (inlet.diameter > mo.diameter + 2 * c.dp) {
        log::warn() << "particles: mechanical valve " << mm(mo.diameter)
                    << " mm leaves a gap to the " << mm(inlet.diameter)
                    << " mm inlet (particles.aortic_valve.mechanical.sewing_cuff is off)";
      }
      json parts = json::array();
      for (const auto& p : mv.parts) parts.push_back({{"name", p.name}, {"mass_g", p.mass * 1e3}});
      s["mechanical_valve"] = {
          {"particles", mv.body.count}, {"parts", parts}, {"centre_mm", vec(mo.centre * 1e3)}};
      set.bodies.push_back(std::move(mv.body));
    } else {
      const Config nc = vc.section("native");
      const Config lc = cfg.section("leaflets");
      std::vector<TriMesh> meshes;
      for (const Config& sc : nc.sections("surfaces")) {
        VSPH_CHECK(kase, "native aortic surfaces need the case file to resolve paths");
        const std::string unit = sc.string("unit");
        const double f = unit == "mm" ? 1e-3 : unit == "cm" ? 1e-2 : 1.0;
        meshes.push_back(read_structure(kase->resolve(sc.string("path")), f));
      }
      if (meshes.empty()) meshes = in.aortic_leaflets;
      VSPH_CHECK(!meshes.empty(),
                 "particles.aortic_valve.native.surfaces: empty and the "
                 "segmentation has no structures/aortic_leaflet_*.vtp");
      const auto sc = nc.numbers_si("source_centre_mm");
      const auto sa = nc.numbers("source_axis");
      VSPH_CHECK(sc.size() == 3 && sa.size() == 3,
                 "particles.aortic_valve.native: source_centre_mm and source_axis need 3 values");
      const double off =
          vc.has("inlet_offset_mm") ? vc.si("inlet_offset_mm") : lo.buffer_layers * c.dp + 2 * c.h;
      const Vec3 centre = inlet.centre + flow * off;
      std::vector<LeafletSet> sets;
      std::vector<Vec3> placed;
      for (size_t i = 0; i < meshes.size(); ++i) {
        TriMesh mid = sheet_mid_surface(meshes[i]);
        place_mesh(mid, Vec3(sc[0], sc[1], sc[2]), Vec3(sa[0], sa[1], sa[2]), centre, flow,
                   nc.number("scale"));
        LeafletOptions o = leaflet_options(lc, c);
        o.thickness = nc.has("thickness_mm")                  ? nc.si("thickness_mm")
                      : mid.point_data.count(kThicknessField) ? -1.0
                                                              : o.thickness;
        o.ventricle_dir = -flow;  // the ventricular face looks upstream
        double rmax = 0;
        for (const auto& p : mid.points) {
          const Vec3 r = p - centre;
          rmax = std::max(rmax, (r - flow * flow.dot(r)).norm());
        }
        const double band = o.edge_band;
        // Border points on the outer rim (the aortic wall) are attached, the rest is free edge.
        o.classify = [centre, flow, rmax, band](const Vec3& q) {
          const Vec3 r = q - centre;
          return (r - flow * flow.dot(r)).norm() >= rmax - band ? int(kFlagFixed | kFlagAnnulus)
                                                                : int(kFlagFreeEdge);
        };
        LeafletSet ls = build_leaflet(mid, int(i), o);
        trim_columns(ls, placed, c.dc);
        const auto p = ls.positions();
        placed.insert(placed.end(), p.begin(), p.end());
        sets.push_back(std::move(ls));
      }
      Body leaf = leaflets_body(sets, lc.si("density"));
      leaf.attributes["valve"] = "native aortic";
      json ls = json::object();
      for (const auto& x : sets) ls[x.name] = leaflet_summary(x);
      s["aortic_leaflets"] = ls;
      solid = body_positions(leaf);
      set.bodies.push_back(std::move(leaf));
    }
  }
  // Fluid and buffer particles give way to the valve (one spacing of clearance).
  size_t removed = 0;
  for (Body* b : {&lp.fluid, &lp.inlet_buffer, &lp.outlet_buffer})
    removed += remove_near(*b, solid, c.dp);
  if (removed) s["fluid_removed_by_valve"] = removed;

  const double cell = c.dp * c.dp * c.dp;
  const double fluid_vol =
      double(lp.fluid.count + lp.inlet_buffer.count + lp.outlet_buffer.count) * cell;
  s["fluid_volume_mm3"] = fluid_vol * 1e9;
  s["fluid_volume_over_lumen"] = fluid_vol / lp.lumen_volume;
  json per_open = json::array();
  for (size_t o = 0; o < L.openings.size(); ++o) {
    size_t n = 0;
    for (const Body* b : {&lp.inlet_buffer, &lp.outlet_buffer})
      for (int id : b->at("opening_id").ints) n += id == int(o);
    per_open.push_back({{"name", L.openings[o].name}, {"kind", L.openings[o].kind}, {"buffer", n}});
  }
  s["openings"] = per_open;
  json wl = json::array();
  for (int k = 0; k < lp.wall_layers; ++k) {
    size_t n = 0;
    for (int x : lp.wall.at("layer").ints) n += x == k;
    wl.push_back(n);
  }
  s["wall_per_layer"] = wl;

  // Kernel support of the fluid next to the wall (Shepard sum over fluid, buffers and wall;
  // not with a valve, whose particles the sum would miss).
  if (solid.empty()) {
    const NearWallSums nw = near_wall_kernel_sums(lp, c.h);
    if (!nw.at.empty()) {
      const KernelSums k = summarise(nw.sum);
      s["near_wall_kernel_sum"] = {
          {"min", k.min}, {"max", k.max}, {"mean", k.mean}, {"particles", k.count}};
      // Issue 4 asks for every sum within 5 % of 1: say where and near which opening it is not.
      size_t worst = 0;
      for (size_t i = 1; i < nw.sum.size(); ++i)
        if (std::abs(nw.sum[i] - 1) > std::abs(nw.sum[worst] - 1)) worst = i;
      if (std::abs(nw.sum[worst] - 1) > 0.05) {
        const Opening* near = &L.openings.front();
        for (const auto& o : L.openings)
          if ((o.centre - nw.at[worst]).norm() < (near->centre - nw.at[worst]).norm()) near = &o;
        const Vec3 x = nw.at[worst] * 1e3;
        const double across = near->diameter / c.dp;
        log::warn() << "particles: near-wall kernel sum " << nw.sum[worst] << " at (" << x.x()
                    << ", " << x.y() << ", " << x.z() << ") mm, outside 1 +- 0.05; nearest "
                    << "opening '" << near->name << "' (" << mm(near->diameter) << " mm, " << across
                    << " spacings across): "
                    << near_wall_sum_advice(across, lo.fluid_relaxation_iterations);
      }
    }
  }
  s["min_distance_fluid_wall_mm"] =
      mm(smallest_distance(body_positions(lp.fluid), body_positions(lp.wall), 4 * c.dp));
  summary["aorta"] = s;

  json op = json::array();
  for (const auto& o : L.openings)
    op.push_back({{"name", o.name},
                  {"kind", o.kind},
                  {"centre", vec(o.centre)},
                  {"normal", vec(o.normal)},
                  {"area", o.area},
                  {"diameter", o.diameter}});
  set.attributes["openings"] = op;
  for (Body* b : {&lp.fluid, &lp.wall, &lp.inlet_buffer, &lp.outlet_buffer})
    set.bodies.insert(set.bodies.begin(), std::move(*b));
}

}  // namespace

ParticleSet generate_particles(const SegmentationInputs& in, const Config& cfg,
                               const std::string& scenario, const Case* kase, json& summary) {
  Common c;
  c.dp = cfg.si("spacing_mm");
  c.h = cfg.number("smoothing_factor") * c.dp;
  c.dc = cfg.has("contact_distance_mm") ? cfg.si("contact_distance_mm") : c.dp;
  c.min_across = int(cfg.integer("min_particles_across"));
  const MemoryEstimate need = estimate_memory(in, cfg, scenario);
  log::info() << "particles: estimated " << need.describe();
  check_memory(need, cfg);
  ParticleSet set;
  set.attributes["spacing"] = c.dp;
  set.attributes["smoothing_length"] = c.h;
  set.attributes["contact_distance"] = c.dc;
  set.attributes["kernel"] = "wendland_c2";
  set.attributes["phase"] = in.landmarks.phase;
  set.attributes["units"] = "SI";
  if (scenario == "mitral_structural")
    mitral(in, cfg, c, set, summary);
  else
    aorta(in, cfg, c, kase, set, summary);

  json counts = json::object();
  double dmin = std::numeric_limits<double>::infinity();
  json mind = json::object();
  for (const Body& b : set.bodies) {
    counts[b.name] = b.count;
    if (b.has("position") && b.kind != "chord") {
      const double d = smallest_distance(body_positions(b), 4 * c.dp);
      if (std::isfinite(d)) {
        mind[b.name] = mm(d);
        dmin = std::min(dmin, d);
      }
    }
    if (b.has("layer") && b.name == "leaflets") {
      json per = json::array();
      int nl = 0;
      for (int l : b.at("layer").ints) nl = std::max(nl, l + 1);
      for (int k = 0; k < nl; ++k) {
        size_t n = 0;
        for (int l : b.at("layer").ints) n += l == k;
        per.push_back(n);
      }
      summary["leaflets_per_layer"] = per;
    }
  }
  summary["counts"] = counts;
  summary["spacing_mm"] = mm(c.dp);
  summary["smoothing_length_mm"] = mm(c.h);
  summary["contact_distance_mm"] = mm(c.dc);
  summary["smallest_distance_mm"] = mind;
  if (std::isfinite(dmin)) summary["smallest_distance_all_bodies_mm"] = mm(dmin);
  return set;
}

StageSpec particles_stage_spec() {
  StageSpec s;
  s.stage = "particles";
  s.tool = "valvesph-particles";
  s.purpose =
      "Turns the segmentation's structures into particle bodies: layered leaflets, chordae, "
      "aortic fluid, wall and buffers, native or mechanical aortic valve (particles.h5).";
  s.scenarios = {"mitral_structural", "aortic_fsi"};
  s.sections = {{"particles", particles_schema()}};
  s.min_in = 1;
  s.max_in = 1;
  s.case_inputs = [](const Case& k, const std::map<std::string, Config>& sec) {
    std::vector<fs::path> files;
    const Config n = sec.at("particles").section("aortic_valve").section("native");
    if (sec.at("particles").section("aortic_valve").string("kind") == "native")
      for (const Config& sc : n.sections("surfaces")) files.push_back(k.resolve(sc.string("path")));
    return files;
  };
  s.run = [](StageContext& ctx) {
    const auto t0 = std::chrono::steady_clock::now();
    SegmentationInputs in = read_segmentation(ctx.in_dirs.at(0));
    json summary = json::object();
    ParticleSet set =
        generate_particles(in, ctx.section("particles"), ctx.kase.scenario, &ctx.kase, summary);
    write_particles_file(ctx.out / "particles.h5", set);
    write_xdmf(ctx.out / "particles.xdmf", "particles.h5", {XdmfFrame{0.0, "/", &set}}, false);
    summary["generation_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& [k, v] : summary["counts"].items())
      log::info() << "particles: " << k << " " << v;
    ctx.summary = summary;
  };
  return s;
}

}  // namespace vsph::pgen
