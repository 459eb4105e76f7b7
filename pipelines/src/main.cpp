// valvesph: the pipeline driver (run, status, demo, batch, cohort); see README "Pipelines".
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "valvesph/core/case.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/interrupt.hpp"
#include "valvesph/pipelines/batch.hpp"
#include "valvesph/pipelines/out_layout.hpp"
#include "valvesph/pipelines/run_case.hpp"
#include "valvesph/pipelines/stages.hpp"
#include "valvesph/pipelines/status.hpp"

namespace vp = vsph::pipe;
namespace fs = std::filesystem;

namespace {

struct Range {
  std::string from, to, only;
  void apply(vp::RunOptions& o) const {
    VSPH_CHECK(only.empty() || (from.empty() && to.empty()),
               "--only cannot be combined with --from or --to");
    o.from = vp::stage_index(!only.empty() ? only : from.empty() ? "segmentation" : from);
    o.to = vp::stage_index(!only.empty() ? only : to.empty() ? "report" : to);
    VSPH_CHECK(o.from <= o.to, "--from " << vp::stages()[o.from].name << " comes after --to "
                                         << vp::stages()[o.to].name);
  }
};

void add_range(CLI::App* c, Range& r) {
  c->add_option("--from", r.from, "first stage to run (earlier ones must be done)");
  c->add_option("--to", r.to, "last stage to run");
  c->add_option("--only", r.only, "run just this stage");
}

// A whole-number option of at least `min`; `meaning` says what the smallest values mean.
CLI::Validator at_least(long long min, const std::string& meaning) {
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        std::size_t used = 0;
        long long n = 0;
        try {
          n = std::stoll(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != v.size()) return "'" + v + "' is not a whole number";
        if (n < min)
          return v + " is out of range (" + std::to_string(min) + " or more" + meaning + ")";
        return {};
      },
      "INT>=" + std::to_string(min));
}

void say(const std::string& line) { std::cout << line << std::endl; }
void echo(const std::string& line) { std::cerr << "    " << line << "\n"; }

fs::path examples_dir() {
  fs::path installed = vp::self_bin_dir() / "../share/valvesph/examples";
  if (fs::is_directory(installed)) return installed.lexically_normal();
#ifdef VALVESPH_EXAMPLES_DIR
  if (fs::is_directory(VALVESPH_EXAMPLES_DIR)) return VALVESPH_EXAMPLES_DIR;
#endif
  VSPH_FAIL(installed.string() << ": examples folder not found (the demo cases live there)");
}

void print_where(const vp::CaseOutcome& c) {
  if (c.case_dir.empty()) return;
  std::cout << "  " << c.case_id << ": " << c.case_dir.string() << "/\n";
  for (const auto& s : c.stages) {
    std::cout << "    " << s.stage << ": ";
    if (s.outcome == "ran" || s.outcome == "skipped")
      std::cout << (c.case_dir / s.stage).string() << "/";
    else if (s.outcome == "not_available")
      std::cout << "not available (" << s.error << ")";
    else if (s.outcome == "failed")
      std::cout << "FAILED: " << s.error;
    else
      std::cout << "not run";
    std::cout << "\n";
  }
  fs::path html = c.case_dir / "report" / "report.html";
  if (fs::exists(html)) std::cout << "    report: " << html.string() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("valvesph: runs the valvesph stages for one case or a cohort, with stage caching",
               "valvesph");
  app.require_subcommand(1);
  std::string bin;
  app.add_option("--bin", bin, "folder of the stage executables (default: this program's)");

  std::string case_file, out, csv;
  Range range;
  bool force = false, quiet = false, no_cohort = false;
  int threads = 0, jobs = 1, row = 0;

  auto* run = app.add_subcommand("run", "run one case through the stages into OUT/<case_id>/");
  run->add_option("case", case_file, "case file (JSON)")->required();
  run->add_option("--out", out, "output folder")->required();
  add_range(run, range);
  run->add_flag("--force", force, "rerun the selected stages even if up to date");
  run->add_option("--threads", threads, "threads per stage (0: all cores)")
      ->check(at_least(0, "; 0: all cores"));
  run->add_flag("--quiet", quiet, "do not echo the stages' output (it is in OUT/<id>/logs/)");

  auto* status = app.add_subcommand("status", "per case and stage: done, stale, failed, missing");
  status->add_option("dir", out, "output folder")->required();

  auto* demo = app.add_subcommand("demo", "run the built-in phantom cases end to end");
  demo->add_option("--out", out, "output folder (default: demo_out)");
  demo->add_flag("--force", force, "rerun every stage");
  demo->add_option("--threads", threads, "threads per stage (0: all cores)")
      ->check(at_least(0, "; 0: all cores"));

  auto* batch = app.add_subcommand("batch", "run every case of a cohort CSV");
  batch->add_option("cohort", csv, "cohort CSV (header with a 'case' column)")->required();
  batch->add_option("--out", out, "output folder")->required();
  batch->add_option("--jobs", jobs, "cases at once")->check(at_least(1, ""));
  batch->add_option("--threads", threads, "cores shared by the jobs (0: all)")
      ->check(at_least(0, "; 0: all cores"));
  batch->add_option("--row", row, "run only this 1-based data row (Slurm array task)")
      ->check(at_least(0, "; 0: every row"));
  add_range(batch, range);
  batch->add_flag("--force", force, "rerun the selected stages even if up to date");
  batch->add_flag("--no-cohort", no_cohort, "skip the cohort tables at the end");

  auto* cohort = app.add_subcommand("cohort", "make the cohort tables from finished reports");
  cohort->add_option("cohort", csv, "cohort CSV")->required();
  cohort->add_option("--out", out, "output folder of the batch")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "valvesph: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  // SIGTERM / SIGINT while a stage runs: passed on to the stage (the solver saves a
  // checkpoint), no further stage or case starts, exit 128 + signal.
  std::optional<vsph::StopRequest> stop;
  if (*run || *demo || *batch) stop.emplace();
  auto stopped = [&] { return vsph::stop_signal() != 0; };
  auto interrupted = [&] {
    const int sig = vsph::stop_signal();
    std::cerr << "valvesph: interrupted by " << vsph::signal_name(sig)
              << ": no further stage was started; run again to continue (the solver resumes "
                 "from its checkpoint)\n";
    return 128 + sig;
  };
  try {
    vp::RunOptions ro;
    ro.bin_dir = bin.empty() ? vp::self_bin_dir() : fs::absolute(bin);
    ro.force = force;
    if (*run) {
      range.apply(ro);
      // A bad case file fails before anything is written.
      vp::check_case_id(vsph::load_case(case_file).id, fs::absolute(case_file));
      vp::prepare_out_root(out);
      vp::require_stages(ro.bin_dir, ro.from, ro.to);
      ro.threads = threads;
      if (!quiet) ro.echo = echo;
      vp::CaseOutcome c = vp::run_case(case_file, out, ro, say);
      for (const auto& e : c.errors())
        std::cerr << "valvesph: error: " << c.case_id << ": " << e << "\n";
      if (stopped()) return interrupted();
      return c.failed() ? 1 : 0;
      return 0;
    }
    if (*status) {
      std::cout << vp::format_status(vp::tree_status(out));
      return 0;
    }
    if (*demo) {
      if (out.empty()) out = "demo_out";
      fs::path ex = examples_dir();
      vp::prepare_out_root(out);
      ro.threads = threads;
      ro.stop_at_unavailable = true;
      ro.echo = echo;
      std::vector<vp::CaseOutcome> cases;
      for (const char* name : {"mitral_phantom", "aorta_phantom"})
        if (!stopped()) cases.push_back(vp::run_case(ex / name / "case.json", out, ro, say));
      if (stopped()) return interrupted();
      std::cout << "valvesph demo: outputs in " << fs::absolute(out).lexically_normal().string()
                << "/\n";
      bool failed = false;
      for (const auto& c : cases) {
        print_where(c);
        failed = failed || c.failed();
      }
      // Last: each report, the file a reader opens.
      for (const auto& c : cases)
        for (const char* f : {"report.html", "report.pdf"})
          if (fs::path p = c.case_dir / "report" / f; !c.case_dir.empty() && fs::exists(p))
            std::cout << "report of " << c.case_id << ": " << p.string() << "\n";
      return failed ? 1 : 0;
    }
    if (*batch) {
      range.apply(ro);
      vp::BatchOptions bo;
      bo.run = ro;
      bo.jobs = jobs;
      bo.total_threads = threads;
      bo.row = row;
      bo.cohort_tables = !no_cohort && row == 0;
      vp::BatchResult r = vp::run_batch(csv, out, bo, say);
      std::cout << vp::format_summary(r);
      if (stopped()) return interrupted();
      return r.failed > 0 || !r.cohort.ok ? 1 : 0;
    }
    if (*cohort) {
      std::vector<vp::CaseOutcome> cases;
      for (const auto& e : vp::read_cohort(csv)) {
        vp::CaseOutcome c;
        c.case_id = e.case_id;
        if (!e.case_id.empty()) c.case_dir = fs::absolute(out).lexically_normal() / e.case_id;
        cases.push_back(c);
      }
      vp::CohortTables t = vp::cohort_tables(ro.bin_dir, out, cases, say);
      std::cout << "cohort tables: " << t.what << "\n";
      return t.ok ? 0 : 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "valvesph: error: " << vsph::error_text(e) << "\n";
    return 1;
  }
  return 0;
}
