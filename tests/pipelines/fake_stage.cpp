// A stand-in for any stage executable (test-only), chosen by its name (valvesph-segment, ...,
// valvesph-report, linked to this program). It honours the stage contract through run_stage:
// manifest, skip rule, staging folder; its output is a digest of its configuration and the
// contents of its inputs, so two runs with the same inputs give byte-identical outputs.
// The fake solver steps through a checkpoint in ctx.scratch and resumes from it.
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

void check_fail(const StageContext& ctx, const std::string& section) {
  VSPH_CHECK(!ctx.section(section).boolean("fail"), section << ".fail: the case asks this stage to fail");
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
  for (; k < steps;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(step_ms));
    state = sha256_string(state + std::to_string(k));
    ++k;
    write_file_atomic(ckpt, std::to_string(k) + " " + state + "\n");
  }
  std::ofstream(ctx.out / "results.txt") << state << "\n";
}

StageSpec spec_for(const std::string& tool) {
  StageSpec s;
  s.tool = tool;
  s.purpose = "fake stage for the pipeline tests";
  auto schema = Schema::make("fake");
  schema->boolean("fail", false, "fail with a one-line error");
  std::string file;
  if (tool == "valvesph-segment") {
    s.stage = "segmentation";
    schema->number("smoothing_mm", "mm", 0.5, 0, 10, "surface smoothing");
    file = "landmarks.json";
  } else if (tool == "valvesph-particles") {
    s.stage = "particles";
    schema->number("spacing_mm", "mm", 1.0, 0.05, 10, "particle spacing");
    s.min_in = s.max_in = 1;
    file = "particles.txt";
  } else if (tool == "valvesph-solve") {
    s.stage = "solver";
    schema->integer("steps", 5, 1, 100000, "time steps");
    schema->integer("step_ms", 0, 0, 10000, "wall time per step");
    s.min_in = s.max_in = 1;
    s.supports_resume = true;
  } else if (tool == "valvesph-metrics") {
    s.stage = "metrics";
    schema->number("threshold_kPa", "kPa", 50, 0, 1000, "contact threshold");
    s.min_in = s.max_in = 3;
    file = "metrics.json";
  } else if (tool == "valvesph-report") {
    s.stage = "report";
    schema->string("title", "", "report title");
    s.min_in = s.max_in = 4;
    file = "report.html";
  } else {
    VSPH_FAIL(tool << ": the fake stage does not know this name");
  }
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

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_stage(argc, argv, spec_for(fs::path(argv[0]).filename().string()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.what());
    return 1;
  }
}
