// The stage body: load the inputs the case names, analyse mitral or aortic geometry, write.
#include "valvesph/segmentation/segment_stage.hpp"

#include <Eigen/Geometry>

#include "stage_helpers.hpp"
#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/phantom/phantoms.hpp"
#include "valvesph/segmentation/leaflet_voxels.hpp"
#include "valvesph/segmentation/mitral.hpp"
#include "valvesph/segmentation/plausibility.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

namespace vsph::seg {
namespace {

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
  const bool ras = in.string("frame") == "RAS";
  Config lm = in.section("landmarks");
  if (lm.has("annulus")) {
    for (auto p : read_points_csv(ctx.kase.resolve(lm.string("annulus"))))
      ex.annulus_points.push_back(to_lps(p, ras));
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
    const Config lf = in.section("leaflets");
    VSPH_CHECK(in.has("label_map") || lf.has("anterior"),
               ctx.kase.file.string()
                   << ": inputs: a mitral case needs a phantom, a label_map or leaflet surfaces");
    VSPH_CHECK(
        in.has("phase"),
        ctx.kase.file.string()
            << ": inputs.phase: required for a mitral label map or surfaces (open or closed)");
    o.phase = in.string("phase");
    if (in.has("label_map")) {
      g = read_case_label_map(ctx.kase, in);
    } else {
      VSPH_CHECK(!ex.annulus_points.empty(),
                 ctx.kase.file.string()
                     << ": inputs.landmarks.annulus: required with leaflet surfaces");
      const fs::path fa = ctx.kase.resolve(lf.string("anterior")),
                     fp = ctx.kase.resolve(lf.string("posterior"));
      g = voxelise_leaflets(read_case_surface(fa, in), read_case_surface(fp, in), ex.annulus_points,
                            sc.number("leaflet_voxel_mm"), lab.anterior, lab.posterior,
                            {fa.string(), fp.string()});
      lab.annulus = std::max(lab.anterior, lab.posterior) + 1;  // absent: the ring is the file's
      log::info() << "segment: leaflet surfaces voxelised to " << g.size.transpose() << " voxels";
    }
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
  o.papillary = {sc.number("papillary_annulus_distance_mm")};
  o.quality_stop = sc.string("mitral_quality") == "stop";
  log::info() << "segment: mitral label map " << g.size.transpose() << " voxels";
  MitralResult R = analyse_mitral(g, lab, o, ex);
  check_mitral_sizes(R.measurements,
                     {g.source.string(), in.has("label_map") ? "" : in.string("unit")});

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
  ctx.summary["mid_surface_quality"] = R.quality;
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
