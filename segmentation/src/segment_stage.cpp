// The stage body: load the inputs the case names, analyse mitral or aortic geometry, write.
#include "valvesph/segmentation/segment_stage.hpp"

#include <Eigen/Geometry>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/phantom/phantoms.hpp"
#include "valvesph/segmentation/aorta.hpp"
#include "valvesph/segmentation/mitral.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

namespace vsph::seg {
namespace {

LabelGrid from_phantom(const phantom::LabelVolume& v, const std::string& name) {
  LabelGrid g;
  g.size = v.size;
  g.spacing.setConstant(v.spacing_mm);
  g.origin = v.origin_mm;
  g.labels.assign(v.labels.begin(), v.labels.end());
  g.source = name;
  return g;
}

Vector3d vec3(const json& j, const std::string& what) {
  VSPH_CHECK(j.is_array() && j.size() == 3, what << ": expected [x, y, z], got " << j.dump());
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// RAS -> LPS: x and y change sign.
Vector3d to_lps(Vector3d p, bool ras) {
  if (ras) p.x() = -p.x(), p.y() = -p.y();
  return p;
}

std::vector<OpeningSpec> declared_openings(const Config& in, bool ras) {
  std::vector<OpeningSpec> out;
  auto list = in.sections("openings");
  for (size_t i = 0; i < list.size(); ++i) {
    const Config& o = list[i];
    const std::string p = "inputs.openings[" + std::to_string(i) + "]";
    auto c = o.numbers("centre"), n = o.numbers("normal");
    VSPH_CHECK(c.size() == 3, p << ".centre: expected 3 numbers");
    VSPH_CHECK(n.size() == 3, p << ".normal: expected 3 numbers");
    out.push_back({o.string("name"), o.string("kind"), to_lps({c[0], c[1], c[2]}, ras),
                   to_lps({n[0], n[1], n[2]}, ras)});
  }
  return out;
}

void write_json(const fs::path& p, const json& j) { write_file_atomic(p, j.dump(2) + "\n"); }

void run_mitral(StageContext& ctx, const Config& in, const Config& sc) {
  LabelGrid g;
  MitralLabels lab;
  MitralOptions o;
  MitralExtras ex;
  const Config labels = in.section("labels");
  lab.annulus = static_cast<int32_t>(labels.integer("annulus"));
  lab.anterior = static_cast<int32_t>(labels.integer("anterior_leaflet"));
  lab.posterior = static_cast<int32_t>(labels.integer("posterior_leaflet"));
  if (labels.has("papillary_anterolateral") != labels.has("papillary_posteromedial"))
    VSPH_FAIL(ctx.kase.file.string() << ": inputs.labels: give both papillary labels or neither");
  if (labels.has("papillary_anterolateral")) {
    lab.papillary_anterolateral = static_cast<int32_t>(labels.integer("papillary_anterolateral"));
    lab.papillary_posteromedial = static_cast<int32_t>(labels.integer("papillary_posteromedial"));
  }
  if (in.has("phantom")) {
    VSPH_CHECK(in.string("phantom") == "mitral",
               ctx.kase.file.string() << ": inputs.phantom: '" << in.string("phantom")
                                      << "' is not a mitral phantom (scenario mitral_structural)");
    phantom::Phantom ph = phantom::make_mitral(in.section("phantom_mitral"));
    g = from_phantom(ph.volume, "mitral phantom");
    lab = MitralLabels{};
    o.phase = ph.landmarks.value("phase", "open");
    const json& t = ph.landmarks.at("papillary_tips");
    ex.papillary_points = {vec3(t.at("anterolateral"), "phantom tip"),
                           vec3(t.at("posteromedial"), "phantom tip")};
  } else {
    VSPH_CHECK(in.has("label_map"),
               ctx.kase.file.string() << ": inputs: a mitral case needs a phantom or a label_map");
    VSPH_CHECK(in.has("phase"),
               ctx.kase.file.string()
                   << ": inputs.phase: required for a mitral label map (open or closed)");
    o.phase = in.string("phase");
    g = read_label_map(ctx.kase.resolve(in.string("label_map")));
  }
  const bool ras = in.string("frame") == "RAS";
  Config lm = in.section("landmarks");
  if (lm.has("annulus")) {
    for (auto p : read_points_csv(ctx.kase.resolve(lm.string("annulus"))))
      ex.annulus_points.push_back(to_lps(p, ras));
  }
  if (lm.has("papillary")) {
    ex.papillary_points.clear();
    for (auto p : read_points_csv(ctx.kase.resolve(lm.string("papillary"))))
      ex.papillary_points.push_back(to_lps(p, ras));
  }
  o.mesh_spacing_mm = sc.number("mesh_spacing_mm");
  o.smoothing_iterations = static_cast<int>(sc.integer("smoothing_iterations"));
  o.annulus_harmonics = static_cast<int>(sc.integer("annulus_harmonics"));
  o.annulus_points = static_cast<int>(sc.integer("annulus_points"));
  auto ald = sc.numbers("anterolateral_direction");
  VSPH_CHECK(ald.size() == 3 && Vector3d(ald[0], ald[1], ald[2]).norm() > 0,
             "segmentation.anterolateral_direction: expected a nonzero [x, y, z]");
  o.anterolateral_direction = Vector3d(ald[0], ald[1], ald[2]);
  o.flip_axis = sc.boolean("flip_valve_axis");
  o.papillary = {sc.number("papillary_depth_mm"), sc.number("papillary_radius_fraction"),
                 sc.number("papillary_angle_deg")};
  log::info() << "segment: mitral label map " << g.size.transpose() << " voxels";
  MitralResult R = analyse_mitral(g, lab, o, ex);

  fs::create_directories(ctx.out / "structures");
  write_vtp(R.anterior.mesh, ctx.out / "structures" / "anterior_leaflet.vtp");
  write_vtp(R.posterior.mesh, ctx.out / "structures" / "posterior_leaflet.vtp");
  write_vtp(R.annulus, ctx.out / "structures" / "annulus.vtp");
  write_json(ctx.out / "landmarks.json", R.landmarks);
  write_json(ctx.out / "measurements.json", R.measurements);
  ctx.summary["kind"] = "mitral";
  ctx.summary["anterior_triangles"] = R.anterior.mesh.tris.size();
  ctx.summary["posterior_triangles"] = R.posterior.mesh.tris.size();
  ctx.summary["mid_surface_inside_label_fraction"] = {R.inside_fraction_anterior,
                                                      R.inside_fraction_posterior};
  ctx.summary["papillary_source"] = R.landmarks["papillary_source"];
}

void run_aorta(StageContext& ctx, const Config& in, const Config& sc) {
  TriMesh lumen;
  std::vector<OpeningSpec> specs;
  std::string source, unit;
  const bool ras = in.string("frame") == "RAS";
  SurfaceOptions so{static_cast<int>(sc.integer("lumen_smoothing_iterations")),
                    sc.number("lumen_passband")};
  if (in.has("phantom")) {
    VSPH_CHECK(in.string("phantom") == "aorta",
               ctx.kase.file.string() << ": inputs.phantom: '" << in.string("phantom")
                                      << "' is not an aorta phantom (scenario aortic_fsi)");
    phantom::Phantom ph = phantom::make_aorta(in.section("phantom_aorta"));
    LabelGrid g = from_phantom(ph.volume, "aorta phantom");
    source = "aorta phantom";
    lumen = label_surface(g, phantom::kLabelLumen, so);
    for (const auto& o : ph.landmarks.at("openings"))
      specs.push_back({o.at("name"), o.at("kind"), vec3(o.at("centre"), "phantom opening"),
                       vec3(o.at("normal"), "phantom opening")});
  } else if (in.has("label_map")) {
    LabelGrid g = read_label_map(ctx.kase.resolve(in.string("label_map")));
    source = g.source.string();
    const int32_t label = static_cast<int32_t>(in.section("labels").integer("lumen"));
    VSPH_CHECK(g.count_label(label) > 0,
               source << ": lumen label " << label << " is absent or empty");
    log::info() << "segment: lumen label map " << g.size.transpose() << " voxels";
    lumen = label_surface(g, label, so);
    if (in.sections("openings").empty()) {
      // Border patches of label pieces not connected to the lumen kept above are not openings.
      InsideTest inside(lumen);
      const double probe = sc.number("opening_probe_mm");
      for (const auto& s : openings_at_image_border(g, label)) {
        if (inside.inside(s.centre - probe * s.normal) &&
            !inside.inside(s.centre + probe * s.normal))
          specs.push_back(s);
        else
          log::warn() << source << ": label patch on the image border at " << s.centre.transpose()
                      << " mm is not part of the main lumen; ignored";
      }
      for (size_t i = 0; i < specs.size(); ++i) {
        specs[i].name = i == 0 ? "inlet" : "outlet_" + std::to_string(i);
        specs[i].kind = i == 0 ? "inlet" : "outlet";
      }
    } else {
      specs = declared_openings(in, ras);
    }
    VSPH_CHECK(!specs.empty(),
               source << ": the lumen does not leave the image and the case declares no openings");
  } else {
    VSPH_CHECK(in.has("surface"),
               ctx.kase.file.string()
                   << ": inputs: an aortic case needs a phantom, label_map or surface");
    fs::path f = ctx.kase.resolve(in.string("surface"));
    source = f.string();
    unit = in.string("unit");
    lumen = read_surface(f);
    const double s = unit == "mm" ? 1.0 : (unit == "cm" ? 10.0 : 1000.0);
    for (auto& p : lumen.points) p = to_lps(s * p, ras);
    check_aorta_size(lumen, source, unit);
    EdgeStats es = edge_stats(lumen);
    if (in.string("surface_kind") == "closed") {
      VSPH_CHECK(es.boundary == 0 && es.non_manifold == 0,
                 source << ": surface is not closed (" << es.boundary << " boundary edges, "
                        << es.non_manifold
                        << " non-manifold edges); cap it or set inputs.surface_kind to open_ends");
    } else {
      auto loops = boundary_loops(lumen);
      VSPH_CHECK(!loops.empty(),
                 source << ": surface_kind is open_ends but the surface has no open ends");
      std::vector<OpeningSpec> found;
      for (const auto& l : loops) {
        std::vector<Vector3d> pts;
        for (int v : l) pts.push_back(lumen.points[v]);
        Polyline pl{pts, true};
        Vector3d c = Vector3d::Zero();
        for (auto& p : pts) c += p;
        c /= double(pts.size());
        Vector3d n = Vector3d::Zero();
        for (size_t i = 0; i < pts.size(); ++i)
          n += (pts[i] - c).cross(pts[(i + 1) % pts.size()] - c);
        found.push_back({"", "outlet", c, n});
      }
      cap_loops(lumen, loops);
      VSPH_CHECK(is_closed(lumen), source << ": surface is not closed after capping its open ends");
      std::sort(found.begin(), found.end(),
                [](auto& a, auto& b) { return a.normal.norm() > b.normal.norm(); });
      for (size_t i = 0; i < found.size(); ++i) {
        found[i].name = i == 0 ? "inlet" : "outlet_" + std::to_string(i);
        found[i].kind = i == 0 ? "inlet" : "outlet";
      }
      specs = found;
    }
    if (signed_volume(lumen) < 0) flip_orientation(lumen);
    if (!in.sections("openings").empty()) specs = declared_openings(in, ras);
    VSPH_CHECK(!specs.empty(),
               source << ": a closed surface needs its openings declared in inputs.openings");
  }
  check_aorta_size(lumen, source, unit);
  VSPH_CHECK(is_closed(lumen), source << ": the lumen surface is not watertight");
  std::vector<Opening> openings =
      measure_openings(lumen, specs, sc.number("opening_probe_mm"), source);

  fs::create_directories(ctx.out / "structures");
  write_vtp(lumen, ctx.out / "structures" / "lumen.vtp");
  json L = {{"units", "mm"}, {"frame", "LPS"}, {"openings", json::array()}};
  for (const auto& o : openings) L["openings"].push_back(opening_json(o));
  write_json(ctx.out / "landmarks.json", L);
  write_json(ctx.out / "measurements.json", lumen_measurements(lumen, openings));
  ctx.summary["kind"] = "aorta";
  ctx.summary["lumen_triangles"] = lumen.tris.size();
  ctx.summary["openings"] = openings.size();
}

}  // namespace

void run_segmentation(StageContext& ctx) {
  const Config& in = ctx.section("inputs");
  const Config& sc = ctx.section("segmentation");
  if (ctx.kase.scenario == "mitral_structural")
    run_mitral(ctx, in, sc);
  else
    run_aorta(ctx, in, sc);
}

}  // namespace vsph::seg
