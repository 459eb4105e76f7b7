#include "valvesph/reports/report_stage.hpp"

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/core/process.hpp"
#include "valvesph/core/version.hpp"
#include "valvesph/reports/pdf.hpp"
#include "valvesph/reports/report.hpp"

namespace vsph::reports {

std::shared_ptr<Schema> report_schema() {
  auto other = Schema::make("another scenario of the same patient");
  other
      ->string("path", "",
               "case output folder OUT/<case_id> (or its metrics folder) of the "
               "other scenario, relative to the case file")
      .required();
  auto s = Schema::make("per-patient report");
  s->string("mitral_regurgitation", "",
            "which EROA grading applies to a mitral case: primary (severe >= 0.40 cm^2) or "
            "secondary (severe >= 0.30 cm^2); empty: from the simulated pathology "
            "(solver.structure.pathology secondary_mr: secondary, else primary)",
            {"", "primary", "secondary"});
  s->boolean("pictures", true, "render the VTK pictures (valve stress, coaptation, wall maps)");
  s->boolean("pdf", true,
             "also print the report to report.pdf with headless Chromium (Debian package "
             "chromium; the stage fails with one line when it is absent)");
  s->integer("picture_width", 800, 200, 4000, "width of each picture in pixels");
  s->integer("picture_height", 600, 200, 4000, "height of each picture in pixels");
  s->number("render_timeout", "s", 120, 5, 3600, "longest time the renderer may take");
  s->section_list("compare", other,
                  "other scenarios of this patient shown side by side (tables, overlaid curves)");
  return s;
}

namespace {

// The MR etiology the solver simulated (its resolved solver.structure.pathology): one
// declaration, not asked again here.
std::string simulated_mr_etiology(const CaseData& c) {
  const StageFolder* solver = c.stage("solver");
  if (!solver) return "primary";
  const json pathology =
      solver->manifest.config.value("/solver/structure/pathology"_json_pointer, json("healthy"));
  return pathology == "secondary_mr" ? "secondary" : "primary";
}

void run(StageContext& ctx) {
  const Config& cfg = ctx.section("report");
  CaseData main = load_case_data(identify_stage_folders(ctx.in_dirs));
  fs::path mj = main.folders.at("metrics").dir / "metrics.json";
  VSPH_CHECK(main.metrics.case_id == ctx.kase.id,
             mj.string() << ": case_id '" << main.metrics.case_id << "' is not the case file's id '"
                         << ctx.kase.id << "'");
  VSPH_CHECK(main.metrics.scenario == ctx.kase.scenario,
             mj.string() << ": scenario '" << main.metrics.scenario << "' is not the case file's '"
                         << ctx.kase.scenario << "'");
  std::vector<CaseData> compared;
  auto others = cfg.sections("compare");
  for (size_t i = 0; i < others.size(); ++i) {
    fs::path dir = ctx.kase.resolve(others[i].string("path"));
    try {
      compared.push_back(load_case_data(case_output_folders(dir)));
    } catch (const Error& e) {
      throw Error(ctx.kase.file.string() + ": report.compare[" + std::to_string(i) +
                  "].path: " + e.what());
    }
    VSPH_CHECK(compared.back().metrics.case_id != ctx.kase.id,
               ctx.kase.file.string() << ": report.compare[" << i << "].path: " << dir.string()
                                      << " is this case itself");
  }
  ReportOptions opt;
  opt.mr_etiology = cfg.string("mitral_regurgitation");
  if (opt.mr_etiology.empty()) opt.mr_etiology = simulated_mr_etiology(main);
  opt.pictures = cfg.boolean("pictures");
  opt.picture_width = static_cast<int>(cfg.integer("picture_width"));
  opt.picture_height = static_cast<int>(cfg.integer("picture_height"));
  opt.render_timeout_s = static_cast<int>(cfg.number("render_timeout"));
  opt.renderer = executable_dir() / "valvesph-render";
  opt.work_dir = ctx.scratch / "render";
  opt.report_config = cfg.values();
  opt.tool_version = tool_version();
  opt.git_commit = git_commit();
  ReportOutput out = build_report(main, compared, opt);
  fs::create_directories(ctx.out / "figures");
  for (const auto& [name, content] : out.figures)
    write_file_atomic(ctx.out / "figures" / name, content);
  write_file_atomic(ctx.out / "report.html", out.html);
  if (cfg.boolean("pdf"))
    print_pdf(ctx.out / "report.html", ctx.out / "report.pdf", ctx.scratch / "pdf",
              opt.render_timeout_s);
  ctx.summary = out.summary;
  log::info() << "valvesph-report: " << out.summary.value("metrics", 0) << " metrics, "
              << out.figures.size() << " figures, " << out.summary.value("warnings", 0)
              << " warnings";
}

}  // namespace

StageSpec report_stage_spec() {
  StageSpec s;
  s.stage = "report";
  s.tool = "valvesph-report";
  s.purpose =
      "Per-patient report (self-contained HTML) from the metrics folder and, optionally, the "
      "segmentation, particles and solver folders.\n"
      "Cohort tables: valvesph-report --cohort DIR_OF_CASE_OUTPUTS --out DIR/cohort";
  s.scenarios = {"mitral_structural", "aortic_fsi"};
  s.sections = {{"report", report_schema()}};
  s.min_in = 1;
  s.max_in = 5;
  s.case_inputs = [](const Case& c, const std::map<std::string, Config>& sec) {
    std::vector<fs::path> files;
    for (const auto& o : sec.at("report").sections("compare"))
      for (auto& f : compared_case_files(c.resolve(o.string("path")))) files.push_back(f);
    return files;
  };
  s.run = run;
  return s;
}

}  // namespace vsph::reports
