// A stand-in for any stage executable (test-only), chosen by its name (valvesph-segment, ...,
// valvesph-report, linked to this program). It honours the stage contract through run_stage:
// manifest, skip rule, staging folder; its output is a digest of its configuration and the
// contents of its inputs, so two runs with the same inputs give byte-identical outputs.
// The fake solver steps through a checkpoint in ctx.scratch and resumes from it.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/hash.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/stage.hpp"

using namespace vsph;

namespace {

// Digest of the stage's sections and its input folders' output contents (not their paths).
std::string digest(const StageContext& ctx) {
  std::string text;
  for (const auto& [name, cfg] : ctx.sections) text += name + cfg.values().dump();
  for (const auto& dir : ctx.in_dirs) {
    auto m = Manifest::read(dir);
    VSPH_CHECK(m, dir.string() << ": no manifest");
    for (const auto& [rel, sha] : m->outputs)
      if (rel != "log.txt") text += rel + sha;
  }
  return sha256_string(text);
}

// Declares every key of `raw` that `schema` does not declare, with the type it has, so the fake
// stage also accepts the real stages' parameters (as in the examples) and records them.
void accept_rest(Schema& schema, const json& raw) {
  if (!raw.is_object()) return;
  for (auto it = raw.begin(); it != raw.end(); ++it) {
    const std::string& k = it.key();
    const json& v = it.value();
    if (schema.find(k)) continue;
    if (v.is_boolean()) {
      schema.boolean(k, false, "accepted");
    } else if (v.is_number_integer()) {
      schema.integer(k, 0, std::nullopt, std::nullopt, "accepted");
    } else if (v.is_number()) {
      schema.number(k, "1", 0, std::nullopt, std::nullopt, "accepted");
    } else if (v.is_string()) {
      schema.string(k, "", "accepted");
    } else if (v.is_object()) {
      auto sub = Schema::make("accepted");
      accept_rest(*sub, v);
      schema.section(k, sub, "accepted");
    } else if (v.is_array() && !v.empty() && v[0].is_object()) {
      auto item = Schema::make("accepted");
      for (const auto& e : v) accept_rest(*item, e);
      schema.section_list(k, item, "accepted");
    } else if (v.is_array()) {
      schema.numbers(k, "1", {}, std::nullopt, std::nullopt, "accepted");
    }
    schema.optional();
  }
}

void check_fail(const StageContext& ctx, const std::string& section) {
  // block_record: the driver's pipeline.json becomes a folder it cannot replace (a full disk's
  // stand-in: the driver's own write fails after the stage).
  if (ctx.section(section).boolean("block_record")) {
    fs::path record = ctx.final_out.parent_path() / "pipeline.json";
    fs::remove(record);
    fs::create_directories(record / "blocked");
  }
  VSPH_CHECK(!ctx.section(section).boolean("fail"),
             section << ".fail: the case asks this stage to fail");
}

// Fake solver: `steps` steps of `step_ms` each, a checkpoint after every step.
void solve(StageContext& ctx) {
  check_fail(ctx, "solver");
  const auto& cfg = ctx.section("solver");
  long long steps = cfg.integer("steps"), step_ms = cfg.integer("step_ms");
  std::string state = digest(ctx);
  long long k = 0;
  fs::path ckpt = ctx.scratch / "checkpoint.txt";
  if (ctx.resume && fs::exists(ckpt)) {
    std::ifstream in(ckpt);
    in >> k >> state;
    ctx.summary["resumed_from_step"] = k;
  }
  fs::create_directories(ctx.scratch);
  ctx.mark_checkpoint_dir(ctx.scratch);
  for (; k < steps;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(step_ms));
    state = sha256_string(state + std::to_string(k));
    ++k;
    write_file_atomic(ckpt, std::to_string(k) + " " + state + "\n");
    // a kill right after this checkpoint, at a step the test chooses
    VSPH_CHECK(k != cfg.integer("die_after_step"), "solver: killed after step " << k);
  }
  std::ofstream(ctx.out / "results.txt") << state << "\n";
}

StageSpec spec_for(const std::string& tool, const json& case_raw) {
  StageSpec s;
  s.tool = tool;
  s.purpose = "fake stage for the pipeline tests";
  s.scenarios = {"mitral_structural", "aortic_fsi"};
  auto schema = Schema::make("fake");
  schema->boolean("fail", false, "fail with a one-line error");
  schema->boolean("block_record", false, "make the driver's pipeline.json unwritable");
  std::string file;
  if (tool == "valvesph-segment") {
    s.stage = "segmentation";
    schema->number("smoothing_mm", "mm", 0.5, 0, 10, "surface smoothing");
    file = "landmarks.json";
  } else if (tool == "valvesph-particles") {
    s.stage = "particles";
    schema->number("spacing_mm", "mm", 1.0, 0.01, 20, "particle spacing");
    s.min_in = s.max_in = 1;
    file = "particles.txt";
  } else if (tool == "valvesph-solve") {
    s.stage = "solver";
    schema->integer("steps", 5, 1, 100000, "time steps");
    schema->integer("step_ms", 0, 0, 10000, "wall time per step");
    schema->integer("die_after_step", 0, 0, 100000,
                    "fail right after this checkpoint, as a kill would (0: never)");
    s.min_in = s.max_in = 1;
    s.supports_resume = true;
    s.resume_ignores = {"/solver/die_after_step"};  // the kill is not part of the run
  } else if (tool == "valvesph-metrics") {
    s.stage = "metrics";
    schema->number("threshold_kPa", "kPa", 50, 0, 1000, "contact threshold");
    s.min_in = s.max_in = 3;
    file = "metrics.json";
  } else if (tool == "valvesph-report") {
    s.stage = "report";
    s.purpose += "; cohort tables: valvesph-report --cohort DIR --out DIR/cohort";
    schema->string("title", "", "report title");
    s.min_in = s.max_in = 4;
    file = "report.html";
  } else {
    VSPH_FAIL(tool << ": the fake stage does not know this name");
  }
  if (case_raw.contains(s.stage)) accept_rest(*schema, case_raw[s.stage]);
  s.sections = {{s.stage, schema}};
  if (s.stage == "solver") {
    s.run = solve;
  } else {
    s.run = [file, stage = s.stage](StageContext& ctx) {
      check_fail(ctx, stage);
      std::ofstream(ctx.out / file) << digest(ctx) << "\n";
    };
  }
  return s;
}

// valvesph-report --cohort DIR --out DIR/cohort: one line per case folder with a report.
int cohort(int argc, char** argv) {
  VSPH_CHECK(argc == 5 && std::string(argv[1]) == "--cohort" && std::string(argv[3]) == "--out",
             "usage: valvesph-report --cohort DIR --out DIR/cohort");
  std::string table = "case,report_sha256\n";
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(argv[2]))
    if (fs::exists(e.path() / "report/report.html")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& d : dirs)
    table += d.filename().string() + "," + sha256_file(d / "report/report.html") + "\n";
  fs::create_directories(argv[4]);
  write_file_atomic(fs::path(argv[4]) / "cohort_long.csv", table);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc > 1 && std::string(argv[1]) == "--cohort") return cohort(argc, argv);
    // The case file is read here only to accept its extra keys; run_stage validates it.
    json raw;
    for (int i = 1; i + 1 < argc; ++i)
      if (std::string(argv[i]) == "--case" && fs::is_regular_file(argv[i + 1])) try {
          raw = read_json_file(argv[i + 1]);
        } catch (const Error&) {
        }
    return run_stage(argc, argv, spec_for(fs::path(argv[0]).filename().string(), raw));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.what());
    return 1;
  }
}
