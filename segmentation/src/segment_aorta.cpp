// The aortic half of the stage: a closed lumen from a phantom, label map or surface, its
// openings (declared planes, caps, open ends or the image border), measurements and outputs.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>

#include "stage_helpers.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/segmentation/aorta.hpp"
#include "valvesph/segmentation/branch_ends.hpp"
#include "valvesph/segmentation/caps.hpp"
#include "valvesph/segmentation/centreline.hpp"
#include "valvesph/segmentation/junctions.hpp"
#include "valvesph/segmentation/lumen_regions.hpp"
#include "valvesph/segmentation/model_faces.hpp"
#include "valvesph/segmentation/plausibility.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

namespace vsph::seg {
namespace {

// Declared openings: centres in inputs.unit and inputs.frame, normals in inputs.frame.
std::vector<OpeningSpec> declared_openings(const Config& in, bool ras) {
  std::vector<OpeningSpec> out;
  const double mm = unit_mm(in);
  auto list = in.sections("openings");
  for (size_t i = 0; i < list.size(); ++i) {
    const Config& o = list[i];
    const std::string p = "inputs.openings[" + std::to_string(i) + "]";
    auto c = o.numbers("centre"), n = o.numbers("normal");
    VSPH_CHECK(c.size() == 3, p << ".centre: expected 3 numbers");
    VSPH_CHECK(n.size() == 3, p << ".normal: expected 3 numbers");
    out.push_back({o.string("name"), o.string("kind"), to_lps(mm * Vector3d(c[0], c[1], c[2]), ras),
                   to_lps({n[0], n[1], n[2]}, ras)});
  }
  return out;
}

// inputs.cap_ids as integers.
std::vector<int> cap_ids(const Config& in) {
  std::vector<int> ids;
  for (double v : in.has("cap_ids") ? in.numbers("cap_ids") : std::vector<double>{}) {
    VSPH_CHECK(v == std::round(v), "inputs.cap_ids: " << v << " is not an integer face id");
    ids.push_back(static_cast<int>(v));
  }
  return ids;
}

std::vector<Cap> declared_caps(const Case& kase, const Config& in) {
  std::vector<Cap> caps;
  const auto list = in.sections("caps");
  VSPH_CHECK(list.empty() || !in.has("cap_surface"),
             kase.file.string() << ": inputs: give caps or cap_surface, not both");
  for (const auto& c : list) {
    const fs::path f = kase.resolve(c.string("file"));
    caps.push_back({c.string("name"), c.string("kind"), read_case_surface(f, in), f.string()});
  }
  if (in.has("cap_surface")) {
    const fs::path f = kase.resolve(in.string("cap_surface"));
    caps =
        split_cap_file(read_case_surface(f, in), in.string("cap_array"), f.string(), cap_ids(in));
  }
  VSPH_CHECK(caps.empty() || in.sections("openings").empty(),
             kase.file.string() << ": inputs: give openings or caps, not both");
  std::set<std::string> names;
  for (const auto& c : caps)
    VSPH_CHECK(names.insert(c.name).second,
               kase.file.string() << ": inputs.caps: opening name '" << c.name << "' given twice");
  return caps;
}

// Openings where the label leaves the image, kept when they open the main lumen.
// Named inlet (the largest) and outlet_1.. by size; all outlets when the inlet is known.
std::vector<OpeningSpec> border_openings(const LabelGrid& g, int32_t label, const TriMesh& lumen,
                                         double probe, bool have_inlet) {
  std::vector<OpeningSpec> specs;
  // Border patches of label pieces not connected to the lumen kept above are not openings.
  InsideTest inside(lumen);
  for (const auto& s : openings_at_image_border(g, label)) {
    if (inside.inside(s.centre - probe * s.normal) && !inside.inside(s.centre + probe * s.normal))
      specs.push_back(s);
    else
      log::warn() << g.source.string() << ": label patch on the image border at "
                  << s.centre.transpose() << " mm is not part of the main lumen; ignored";
  }
  for (size_t i = 0; i < specs.size(); ++i) {
    const size_t k = i + have_inlet;
    specs[i].name = k == 0 ? "inlet" : "outlet_" + std::to_string(k);
    specs[i].kind = k == 0 ? "inlet" : "outlet";
  }
  return specs;
}

// Boundary loops of an open surface as openings (largest inlet), the loops capped by fans.
std::vector<OpeningSpec> cap_open_ends(TriMesh& lumen, const std::string& source) {
  auto loops = boundary_loops(lumen);
  VSPH_CHECK(!loops.empty(),
             source << ": surface_kind is open_ends but the surface has no open ends");
  std::vector<OpeningSpec> found;
  for (const auto& l : loops) {
    std::vector<Vector3d> pts;
    for (int v : l) pts.push_back(lumen.points[v]);
    Vector3d c = Vector3d::Zero();
    for (auto& p : pts) c += p;
    c /= double(pts.size());
    Vector3d n = Vector3d::Zero();
    for (size_t i = 0; i < pts.size(); ++i) n += (pts[i] - c).cross(pts[(i + 1) % pts.size()] - c);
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
  return found;
}

// The inflow opening: the one named inlet, else the widest of kind inlet (-1: none).
int main_inlet(const std::vector<Opening>& o) {
  int k = -1;
  for (size_t i = 0; i < o.size(); ++i) {
    if (o[i].kind != "inlet") continue;
    if (o[i].name == "inlet") return static_cast<int>(i);
    if (k < 0 || o[i].area_mm2 > o[k].area_mm2) k = static_cast<int>(i);
  }
  return k;
}

int widest_outlet(const std::vector<Opening>& o) {
  int k = -1;
  for (size_t i = 0; i < o.size(); ++i)
    if (o[i].kind == "outlet" && (k < 0 || o[i].area_mm2 > o[k].area_mm2)) k = static_cast<int>(i);
  return k;
}

// Default centreline voxel: 1/20 of the narrower opening's diameter, at most 1 mm, coarser
// where the lumen's box would hold more than 16 million voxels.
double centreline_voxel(const TriMesh& lumen, const Opening& a, const Opening& b) {
  const auto box = bounds(lumen);
  const double vol = (box.col(1) - box.col(0)).prod();
  return std::max(
      {std::min(1.0, std::min(a.diameter_mm, b.diameter_mm) / 20), 0.1, std::cbrt(vol / 16e6)});
}

}  // namespace

double unit_mm(const Config& in) {
  const std::string unit = in.string("unit");
  return unit == "mm" ? 1.0 : (unit == "cm" ? 10.0 : 1000.0);
}

TriMesh read_case_surface(const fs::path& f, const Config& in) {
  const double s = unit_mm(in);
  TriMesh m = read_surface(f);
  for (auto& p : m.points) p = to_lps(s * p, in.string("frame") == "RAS");
  return m;
}

void run_aorta(StageContext& ctx, const Config& in, const Config& sc) {
  TriMesh lumen;
  std::vector<OpeningSpec> specs;
  std::string source, unit;
  const bool ras = in.string("frame") == "RAS";
  const double probe = sc.number("opening_probe_mm");
  SurfaceOptions so{static_cast<int>(sc.integer("lumen_smoothing_iterations")),
                    sc.number("lumen_passband")};
  std::vector<Cap> caps = declared_caps(ctx.kase, in);
  const auto junctions = in.sections("junctions");
  VSPH_CHECK(junctions.empty() || (in.has("label_map") && caps.empty()),
             ctx.kase.file.string() << ": inputs.junctions: needs a label_map, and no caps");
  bool closed_by_caps = false;
  if (in.has("phantom")) {
    VSPH_CHECK(in.string("phantom") == "aorta",
               ctx.kase.file.string() << ": inputs.phantom: '" << in.string("phantom")
                                      << "' is not an aorta phantom (scenario aortic_fsi)");
    VSPH_CHECK(caps.empty(), ctx.kase.file.string()
                                 << ": inputs: the aorta phantom has its own openings; no caps");
    phantom::Phantom ph = phantom::make_aorta(in.section("phantom_aorta"));
    LabelGrid g = from_phantom(ph.volume, "aorta phantom");
    source = "aorta phantom";
    lumen = label_surface(g, phantom::kLabelLumen, so);
    for (const auto& o : ph.landmarks.at("openings"))
      specs.push_back({o.at("name"), o.at("kind"), vec3(o.at("centre"), "phantom opening"),
                       vec3(o.at("normal"), "phantom opening")});
  } else if (in.has("label_map")) {
    std::vector<int32_t> junction_label;
    LabelGrid g = read_case_label_map(ctx.kase, in, &junction_label);
    source = g.source.string();
    const int32_t label = static_cast<int32_t>(in.section("labels").integer("lumen"));
    VSPH_CHECK(g.count_label(label) > 0,
               source << ": lumen label " << label << " is absent or empty");
    log::info() << "segment: lumen label map " << g.size.transpose() << " voxels";
    bool have_inlet = false;
    for (size_t i = 0; i < junctions.size(); ++i) {
      const std::string what =
          ctx.kase.file.string() + ": inputs.junctions[" + std::to_string(i) + "]";
      for (auto& o : openings_at_label(g, label, junction_label[i], junctions[i].string("name"),
                                       junctions[i].string("kind"), what))
        specs.push_back(o);
      have_inlet |= junctions[i].string("kind") == "inlet";
    }
    std::vector<OpeningSpec> ends;
    if (in.boolean("open_branch_ends")) {
      const auto seeds = opening_voxels(g, label, junction_label);
      VSPH_CHECK(!seeds.empty(), source << ": inputs.open_branch_ends: the lumen neither leaves "
                                           "the image nor meets a junction label to measure from");
      ends = cut_branch_ends(g, label, seeds);
    }
    lumen = label_surface(g, label, so);
    std::vector<OpeningSpec> more;
    if (!in.sections("openings").empty())
      more = declared_openings(in, ras);
    else if (caps.empty())
      more = border_openings(g, label, lumen, probe, have_inlet);
    specs.insert(specs.end(), more.begin(), more.end());
    specs.insert(specs.end(), ends.begin(), ends.end());
    VSPH_CHECK(!specs.empty() || !caps.empty(),
               source << ": the lumen does not leave the image and the case declares no openings");
  } else {
    VSPH_CHECK(in.has("surface"),
               ctx.kase.file.string()
                   << ": inputs: an aortic case needs a phantom, label_map or surface");
    fs::path f = ctx.kase.resolve(in.string("surface"));
    source = f.string();
    unit = in.string("unit");
    lumen = read_case_surface(f, in);
    check_aorta_size(lumen, {source, unit});
    EdgeStats es = edge_stats(lumen);
    VSPH_CHECK(es.non_manifold == 0,
               source << ": surface has " << es.non_manifold << " non-manifold edges");
    // A model tagged by face (SimVascular): its cap faces are the openings.
    const std::string fa = in.string("face_array");
    if (caps.empty() && in.sections("openings").empty() && es.boundary == 0 &&
        lumen.cell_data.count(fa)) {
      caps = caps_from_model_faces(lumen, fa, cap_ids(in),
                                   in.has("inlet_face") ? in.string("inlet_face") : "", f);
      closed_by_caps = true;  // its cap triangles are tagged already
    } else if (!caps.empty()) {
      // Caps close the open ends; a closed surface keeps its own ends, the caps sit on them.
      if (es.boundary > 0) close_with_caps(lumen, caps, source);
      closed_by_caps = es.boundary > 0;
    } else if (in.string("surface_kind") == "closed") {
      VSPH_CHECK(es.boundary == 0,
                 source << ": surface is not closed (" << es.boundary
                        << " boundary edges); cap it, give caps or set inputs.surface_kind to "
                           "open_ends");
    } else {
      specs = cap_open_ends(lumen, source);
    }
    if (signed_volume(lumen) < 0) flip_orientation(lumen);
    if (!in.sections("openings").empty()) specs = declared_openings(in, ras);
    VSPH_CHECK(!specs.empty() || !caps.empty(),
               source << ": a closed surface needs its openings declared in inputs.openings");
  }
  check_aorta_size(lumen, {source, unit});
  VSPH_CHECK(is_closed(lumen), source << ": the lumen surface is not watertight");
  std::vector<Opening> openings =
      caps.empty() ? measure_openings(lumen, specs, probe, source)
                   : openings_from_caps(lumen, caps, closed_by_caps, probe, source);
  check_aorta_openings(openings, {source, unit});

  json L = {{"units", "mm"}, {"frame", "LPS"}, {"openings", json::array()}};
  for (const auto& o : openings) L["openings"].push_back(opening_json(o));
  int descending = -1;
  if (sc.string("lumen_regions") == "auto") {
    const RegionResult rr = tag_lumen_regions(lumen, openings);
    if (rr.tagged) {
      descending = rr.descending;
      json b = json::array();
      for (int k : rr.branches) b.push_back(openings[k].name);
      L["region_openings"] = {{"descending", openings[rr.descending].name}, {"branches", b}};
    } else {
      log::info() << source << ": lumen regions not tagged (" << rr.reason << ")";
    }
    ctx.summary["lumen_regions"] = rr.tagged ? "tagged" : "not tagged: " + rr.reason;
  }

  std::string centreline_csv_text;
  if (sc.string("centreline") == "auto") {
    const int in_k = main_inlet(openings),
              out_k = descending >= 0 ? descending : widest_outlet(openings);
    if (in_k < 0 || out_k < 0) {
      ctx.summary["centreline"] = "not computed: no inlet and outlet to join";
    } else {
      const double h = sc.has("centreline_voxel_mm")
                           ? sc.number("centreline_voxel_mm")
                           : centreline_voxel(lumen, openings[in_k], openings[out_k]);
      const Centreline c = lumen_centreline(lumen, openings, in_k, out_k, h, source);
      centreline_csv_text = centreline_csv(c.points);
      L["centreline"] = {{"file", "centreline.csv"},
                         {"from", c.from},
                         {"to", c.to},
                         {"length_mm", c.points.back().s_mm},
                         {"voxel_mm", h}};
      ctx.summary["centreline"] = L["centreline"];
    }
  }

  fs::create_directories(ctx.out / "structures");
  write_vtp(lumen, ctx.out / "structures" / "lumen.vtp");
  if (!centreline_csv_text.empty())
    write_file_atomic(ctx.out / "centreline.csv", centreline_csv_text);
  const TriMesh cap_mesh = caps_of(lumen);
  if (!cap_mesh.tris.empty()) write_vtp(cap_mesh, ctx.out / "structures" / "caps.vtp");
  write_json(ctx.out / "landmarks.json", L);
  write_json(ctx.out / "measurements.json", lumen_measurements(lumen, openings));
  ctx.summary["kind"] = "aorta";
  ctx.summary["lumen_triangles"] = lumen.tris.size();
  ctx.summary["openings"] = openings.size();
  const std::string from = !caps.empty()                     ? "caps"
                           : in.sections("openings").empty() ? "found"
                                                             : "declared";
  ctx.summary["opening_source"] = junctions.empty() ? from : "junctions and " + from;
}

}  // namespace vsph::seg
