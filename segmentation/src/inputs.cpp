// Case-file schemas of the segmentation stage and the input files they name.
#include "stage_helpers.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/phantom/phantoms.hpp"
#include "valvesph/segmentation/junctions.hpp"
#include "valvesph/segmentation/segment_stage.hpp"

namespace vsph::seg {

std::shared_ptr<Schema> inputs_schema() {
  auto labels = Schema::make("label values of the structures in the label map");
  labels->integer("annulus", 1, 0, 1e9, "mitral annulus")
      .integer("anterior_leaflet", 2, 0, 1e9, "mitral anterior leaflet")
      .integer("posterior_leaflet", 3, 0, 1e9, "mitral posterior leaflet")
      .integer("papillary_anterolateral", 0, 0, 1e9, "anterolateral papillary muscle")
      .optional()
      .integer("papillary_posteromedial", 0, 0, 1e9, "posteromedial papillary muscle")
      .optional()
      .integer("lumen", 1, 0, 1e9, "aortic lumen");
  auto segments = Schema::make(
      "structure -> segment name in a 3D Slicer segmentation (.seg.nrrd); when any is given "
      "the label map holds only the named segments, each with its value from labels");
  for (const char* k : {"annulus", "anterior_leaflet", "posterior_leaflet",
                        "papillary_anterolateral", "papillary_posteromedial", "lumen"})
    segments->string(k, "", std::string("segment name of the ") + k).optional();
  auto landmarks = Schema::make("optional landmark files, CSV x_mm,y_mm,z_mm with a header line");
  landmarks->string("annulus", "", "ordered or unordered annulus ring points")
      .optional()
      .string("papillary", "", "papillary muscle tip (head) points, both muscles")
      .optional();
  auto opening = Schema::make("an aortic opening (inlet or outlet) as a plane");
  opening->string("name", "", "opening name")
      .required()
      .string("kind", "outlet", "inlet or outlet", {"inlet", "outlet"})
      .numbers("centre", "", {}, std::nullopt, std::nullopt,
               "a point of the opening plane near its centre, in inputs.unit and "
               "inputs.frame (like the surface's points; a label map's physical coordinates)")
      .required()
      .numbers("normal", "1", {}, std::nullopt, std::nullopt,
               "plane normal in inputs.frame (either sign: the outward one is found)")
      .required();
  auto junction = Schema::make("an aortic opening where the lumen label touches another label");
  junction->string("name", "", "opening name")
      .required()
      .string("kind", "inlet", "inlet or outlet", {"inlet", "outlet"})
      .string("label", "",
              "the neighbouring label: a value (\"3\"), a segment name of the .seg.nrrd, or a "
              "whole-heart structure name (myocardium, left_atrium, left_ventricle, right_atrium, "
              "right_ventricle, aorta, pulmonary_artery = MM-WHS values 1-7; TotalSegmentator "
              "and 3D Slicer names of them too)")
      .required();
  auto cap = Schema::make("an aortic opening given by its cap surface");
  cap->string("name", "", "opening name")
      .required()
      .string("kind", "outlet", "inlet or outlet", {"inlet", "outlet"})
      .string("file", "", "cap surface (.stl, .vtp, .vtk, .obj), flat, in unit and frame")
      .required();
  auto leaflets = Schema::make(
      "mitral leaflets as closed segmented surfaces (.stl, .vtp, .vtk, .obj) in unit and frame; "
      "needs landmarks.annulus and phase");
  leaflets->string("anterior", "", "anterior leaflet surface")
      .optional()
      .string("posterior", "", "posterior leaflet surface")
      .optional();
  auto s = Schema::make("input data: one of phantom, label_map, surface or leaflets");
  s->string("phantom", "", "built-in phantom generated in-process", {"mitral", "aorta"})
      .optional()
      .section("phantom_mitral", phantom::mitral_schema(), "mitral phantom parameters")
      .section("phantom_aorta", phantom::aorta_schema(), "aorta phantom parameters")
      .string("label_map", "", "label map (.nii, .nii.gz, .nrrd, .seg.nrrd, .mha, .mhd), LPS mm")
      .optional()
      .section("labels", labels, "structure -> label value")
      .section("segments", segments, "structure -> segment name (.seg.nrrd)")
      .string("surface", "", "aortic lumen surface (.stl, .vtp, .vtk, .obj)")
      .optional()
      .section("leaflets", leaflets, "mitral leaflet surfaces (instead of a label map)")
      .string("unit", "mm",
              "length unit of the surface, cap and leaflet files and of declared opening centres "
              "(label maps and landmark CSVs are mm)",
              {"mm", "cm", "m"})
      .string("frame", "LPS", "frame of the surface, landmark files and openings", {"LPS", "RAS"})
      .string("surface_kind", "closed",
              "closed: must be watertight; open_ends: its boundary loops are the openings (capped)",
              {"closed", "open_ends"})
      .section("landmarks", landmarks, "optional landmark files")
      .string("phase", "", "phase the valve was segmented in (required for mitral label maps)",
              {"open", "closed"})
      .optional()
      .section_list("openings", opening,
                    "aortic openings (else from the phantom, caps, open ends or the image border)")
      .boolean("open_branch_ends", false,
               "label map: cut each branch that ends inside the image (longer than 1.5 "
               "diameters and 10 mm) square half a diameter from its end, as an outlet "
               "branch_end_N")
      .section_list("junctions", junction,
                    "label map: openings where the lumen label touches a neighbouring label (the "
                    "inlet at the left ventricle); with them, the image border gives the outlets")
      .section_list("caps", cap,
                    "aortic openings as cap surfaces, one file each: they close the open ends "
                    "of the surface, or sit at the ends of a closed lumen")
      .string("cap_surface", "",
              "all caps in one file: one cap per value of cell array cap_array, else per "
              "connected piece; named inlet (largest) and outlet_1.. by area")
      .optional()
      .string("cap_array", "CellEntityIds", "cell array of cap_surface telling its caps apart")
      .numbers("cap_ids", "1", {}, 0, std::nullopt,
               "values of cap_array (cap_surface) or face_array (surface) that are caps; the "
               "other values (a wall) are not openings")
      .optional()
      .string("face_array", "ModelFaceID",
              "cell array of a closed surface tagging its faces (SimVascular); with it, the "
              "cap faces (cap_ids, else the .mdl beside the surface) are the openings")
      .string("inlet_face", "", "name of the cap face that is the inlet (default: the largest)")
      .optional();
  return s;
}

std::shared_ptr<Schema> segmentation_schema() {
  auto s = Schema::make("segmentation parameters");
  s->number("mesh_spacing_mm", "mm", 1.0, 0.2, 5.0, "leaflet mid-surface node spacing")
      .integer("smoothing_iterations", 10, 0, 200, "Taubin passes on the leaflet mid-surfaces")
      .integer("annulus_harmonics", 8, 2, 30, "Fourier harmonics of the annulus curve")
      .integer("annulus_points", 180, 24, 2000, "points of the written annulus curve")
      .numbers("anterolateral_direction", "1", {1.0, 0.0, 0.0}, std::nullopt, std::nullopt,
               "direction (image frame) towards the anterolateral commissure; LPS +x is the "
               "patient's left; set it for echo volumes in the probe's frame")
      .boolean("flip_valve_axis", false, "reverse the valve axis found from the leaflets' side")
      // Sakai et al. 1999 (J Thorac Cardiovasc Surg 118:636): 23.2-23.5 mm, SD 3.6-4.0 mm.
      .number("papillary_annulus_distance_mm", "mm", 23.5, 10.0, 50.0,
              "estimated tips: distance from each tip to its trigone and scallop-cleft "
              "annulus points (2 and 4 clock hours from the anterior midpoint)")
      .string("mitral_quality", "stop",
              "stop: a leaflet mid-surface past a quality stop threshold (over the orifice, "
              "label lost, middle cut short) is an error; warn: a warning only",
              {"stop", "warn"})
      .number("leaflet_voxel_mm", "mm", 0.5, 0.1, 2.0,
              "voxel size the leaflet surfaces are turned into labels at")
      .integer("lumen_smoothing_iterations", 20, 0, 500,
               "windowed-sinc passes on the lumen surface")
      .number("lumen_passband", "1", 0.1, 0.001, 2.0, "windowed-sinc pass band (smaller: smoother)")
      .number("opening_probe_mm", "mm", 2.0, 0.1, 20.0,
              "inside/outside probe distance and cross-section depth at openings")
      .string("lumen_regions", "auto",
              "auto: tag ascending / arch / branches / descending on lumen.vtp when the "
              "openings make an aortic arch; none: no region tags",
              {"auto", "none"})
      .string("centreline", "auto",
              "auto: write centreline.csv, the lumen centreline from the inlet to the "
              "descending aorta (else the widest outlet); none: no centreline",
              {"auto", "none"})
      .number("centreline_voxel_mm", "mm", 1.0, 0.1, 5.0,
              "voxel of the centreline's distance map; default: 1/20 of the narrower of its "
              "two openings, at most 1 mm (coarser above 16 million voxels)")
      .optional();
  return s;
}

std::vector<fs::path> case_input_files(const Case& c, const std::map<std::string, Config>& s) {
  const Config& in = s.at("inputs");
  std::vector<fs::path> files;
  const Config lf = in.section("leaflets");
  VSPH_CHECK(lf.has("anterior") == lf.has("posterior"),
             c.file.string() << ": inputs.leaflets: give both anterior and posterior");
  const int given =
      in.has("phantom") + in.has("label_map") + in.has("surface") + lf.has("anterior");
  VSPH_CHECK(given == 1, c.file.string()
                             << ": inputs: give exactly one of phantom, label_map, surface, "
                                "leaflets (got "
                             << given << ")");
  for (const char* k : {"label_map", "surface"})
    if (in.has(k)) files.push_back(c.resolve(in.string(k)));
  for (const char* k : {"anterior", "posterior"})
    if (lf.has(k)) files.push_back(c.resolve(lf.string(k)));
  Config lm = in.section("landmarks");
  for (const char* k : {"annulus", "papillary"})
    if (lm.has(k)) files.push_back(c.resolve(lm.string(k)));
  for (const auto& cap : in.sections("caps")) files.push_back(c.resolve(cap.string("file")));
  if (in.has("cap_surface")) files.push_back(c.resolve(in.string("cap_surface")));
  for (const auto& f : files)
    VSPH_CHECK(fs::is_regular_file(f),
               f.string() << ": input file named in " << c.file.string() << " does not exist");
  return files;
}

LabelGrid read_case_label_map(const Case& c, const Config& in, std::vector<int32_t>* junctions) {
  LabelGrid g = read_label_map(c.resolve(in.string("label_map")));
  const Config seg = in.section("segments"), labels = in.section("labels");
  std::vector<std::pair<std::string, int32_t>> wanted;
  std::vector<std::string> what;
  for (const char* k : {"annulus", "anterior_leaflet", "posterior_leaflet",
                        "papillary_anterolateral", "papillary_posteromedial", "lumen"})
    if (seg.has(k)) {
      const int32_t value = labels.has(k) ? static_cast<int32_t>(labels.integer(k)) : 0;
      VSPH_CHECK(value > 0, c.file.string() << ": inputs.segments." << k
                                            << " needs a positive inputs.labels." << k);
      wanted.push_back({seg.string(k), value});
      what.push_back(std::string("inputs.segments.") + k);
    }
  // Junction labels: a value, a segment of the file, or a whole-heart structure name. With
  // inputs.segments the named segments are selected too, at values above every label's.
  const auto list = in.sections("junctions");
  std::vector<int32_t> values;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string key = "inputs.junctions[" + std::to_string(i) + "].label";
    const std::string text = list[i].string("label");
    const auto digits = text.find_first_not_of("0123456789");
    if (!text.empty() && digits == std::string::npos) {
      values.push_back(static_cast<int32_t>(std::stol(text.substr(0, 9))));
      VSPH_CHECK(values.back() > 0, c.file.string()
                                        << ": " << key << ": label 0 is the background");
    } else if (auto s = find_segment(g, text)) {
      VSPH_CHECK(!wanted.empty() || s->layer == 0,
                 c.file.string() << ": " << key << ": segment '" << s->name << "' is in layer "
                                 << s->layer << " of " << g.source.string()
                                 << "; name the lumen's segment in inputs.segments too");
      if (wanted.empty()) {
        values.push_back(s->value);
      } else {
        values.push_back(static_cast<int32_t>(100000 + i));
        wanted.push_back({s->name, values.back()});
        what.push_back(key);
      }
    } else if (auto v = whole_heart_label(text)) {
      values.push_back(*v);
    } else {
      VSPH_FAIL(c.file.string() << ": " << key << ": '" << text
                                << "' is neither a label value, a segment of " << g.source.string()
                                << " nor a whole-heart structure name");
    }
  }
  if (junctions) *junctions = values;
  return wanted.empty() ? g : select_segments(g, wanted, what);
}

StageSpec segmentation_stage() {
  StageSpec s;
  s.stage = "segmentation";
  s.tool = "valvesph-segment";
  s.purpose =
      "Label maps and surfaces -> leaflet mid-surfaces, annulus, aortic lumen, landmarks "
      "and measurements (mm, LPS).";
  s.scenarios = {"mitral_structural", "aortic_fsi"};
  s.sections = {{"inputs", inputs_schema()}, {"segmentation", segmentation_schema()}};
  s.min_in = s.max_in = 0;
  s.case_inputs = case_input_files;
  s.run = run_segmentation;
  return s;
}

}  // namespace vsph::seg
