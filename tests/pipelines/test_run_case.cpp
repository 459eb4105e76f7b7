#include <gtest/gtest.h>

#include "pipeline_test_util.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/pipelines/run_case.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

struct Fixture {
  fs::path dir, bin, out;
  std::vector<std::string> lines;
  explicit Fixture(const std::string& name, const std::set<std::string>& absent = {})
      : dir(fresh_dir(name)), bin(fake_bin(dir, absent)), out(dir / "out") {}
  ~Fixture() { fs::remove_all(dir); }
  RunOptions opts() const {
    RunOptions o;
    o.bin_dir = bin;
    o.threads = 1;
    return o;
  }
  CaseOutcome run(const fs::path& c, const RunOptions& o) {
    return run_case(c, out, o, [&](const std::string& l) { lines.push_back(l); });
  }
  CaseOutcome run(const fs::path& c) { return run(c, opts()); }
};

std::vector<std::string> outcomes(const CaseOutcome& c) {
  std::vector<std::string> v;
  for (const auto& s : c.stages) v.push_back(s.stage + "=" + s.outcome);
  return v;
}

using V = std::vector<std::string>;

}  // namespace

TEST(PipeRunCase, RunsTheChainThenSkipsIt) {
  Fixture f("chain");
  fs::path c = write_case(f.dir, "p01");
  CaseOutcome r = f.run(c);
  EXPECT_FALSE(r.failed()) << r.error;
  EXPECT_EQ(outcomes(r),
            (V{"segmentation=ran", "particles=ran", "solver=ran", "metrics=ran", "report=ran"}));
  for (const auto& s : stages()) {
    auto m = Manifest::read(f.out / "p01" / s.name);
    ASSERT_TRUE(m) << s.name;
    EXPECT_EQ(m->status, "ok");
    EXPECT_TRUE(fs::exists(f.out / "p01/logs" / (s.name + ".log")));
  }
  EXPECT_EQ(outcome(f.out / "p01", "report"), "ran");
  r = f.run(c);
  EXPECT_EQ(outcomes(r), (V{"segmentation=skipped", "particles=skipped", "solver=skipped",
                            "metrics=skipped", "report=skipped"}));
  EXPECT_FALSE(r.any_ran());
}

TEST(PipeRunCase, AChangedSectionRerunsItsStageAndEverythingAfter) {
  Fixture f("rerun");
  fs::path c = write_case(f.dir, "p01");
  ASSERT_FALSE(f.run(c).failed());
  write_case(f.dir, "p01", {{"metrics", {{"threshold_kPa", 80}}}});
  EXPECT_EQ(outcomes(f.run(c)), (V{"segmentation=skipped", "particles=skipped", "solver=skipped",
                                   "metrics=ran", "report=ran"}));
  write_case(f.dir, "p01",
             {{"metrics", {{"threshold_kPa", 80}}}, {"particles", {{"spacing_mm", 0.5}}}});
  EXPECT_EQ(outcomes(f.run(c)), (V{"segmentation=skipped", "particles=ran", "solver=ran",
                                   "metrics=ran", "report=ran"}));
  RunOptions o = f.opts();
  o.force = true;
  EXPECT_EQ(outcomes(f.run(c, o)),
            (V{"segmentation=ran", "particles=ran", "solver=ran", "metrics=ran", "report=ran"}));
}

TEST(PipeRunCase, FromToAndOnlySelectStages) {
  Fixture f("range");
  fs::path c = write_case(f.dir, "p01");
  RunOptions o = f.opts();
  o.from = o.to = stage_index("metrics");
  CaseOutcome r = f.run(c, o);
  ASSERT_TRUE(r.failed());
  EXPECT_NE(r.error.find("stage segmentation has not finished"), std::string::npos) << r.error;
  EXPECT_FALSE(fs::exists(f.out / "p01/metrics"));
  o.from = 0;
  o.to = stage_index("particles");
  EXPECT_EQ(outcomes(f.run(c, o)), (V{"segmentation=ran", "particles=ran"}));
  EXPECT_FALSE(fs::exists(f.out / "p01/solver"));
  o.from = stage_index("solve");
  o.to = 4;
  EXPECT_EQ(outcomes(f.run(c, o)), (V{"solver=ran", "metrics=ran", "report=ran"}));
  o.from = o.to = stage_index("solver");
  o.force = true;
  EXPECT_EQ(outcomes(f.run(c, o)), (V{"solver=ran"}));
  EXPECT_THROW(stage_index("mesh"), Error);
}

TEST(PipeRunCase, AFailingStageStopsTheChainAndIsRecorded) {
  Fixture f("fail");
  fs::path c = write_case(f.dir, "p01", {{"solver", {{"fail", true}}}});
  CaseOutcome r = f.run(c);
  ASSERT_TRUE(r.failed());
  EXPECT_EQ(outcomes(r), (V{"segmentation=ran", "particles=ran", "solver=failed", "metrics=not_run",
                            "report=not_run"}));
  EXPECT_NE(r.error.find("solver.fail: the case asks this stage to fail"), std::string::npos)
      << r.error;
  EXPECT_FALSE(fs::exists(f.out / "p01/solver"));
  auto rec = CaseRecord::read(f.out / "p01");
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->stages.at("solver").outcome, "failed");
  EXPECT_NE(rec->stages.at("solver").error.find("valvesph-solve: error:"), std::string::npos);
}

TEST(PipeRunCase, AStageNotBuiltEndsTheChainOrFails) {
  Fixture f("absent", {"solver", "metrics", "report"});
  fs::path c = write_case(f.dir, "p01");
  RunOptions o = f.opts();
  o.stop_at_unavailable = true;
  CaseOutcome r = f.run(c, o);
  EXPECT_FALSE(r.failed());
  EXPECT_EQ(outcomes(r), (V{"segmentation=ran", "particles=ran", "solver=not_available"}));
  EXPECT_FALSE(r.all_available());
  o.stop_at_unavailable = false;
  r = f.run(c, o);
  EXPECT_TRUE(r.failed());
  EXPECT_NE(r.error.find("valvesph-solve is not built"), std::string::npos) << r.error;
  try {
    require_stages(f.bin, 0, 4);
    ADD_FAILURE() << "require_stages accepted a missing stage";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              (f.bin / "valvesph-solve").string() +
                  ": stage executable not found (stage solver is not built; --to particles "
                  "runs the stages before it)");
  }
  EXPECT_NO_THROW(require_stages(f.bin, 0, 1));
}

TEST(PipeRunCase, ResumesTheSolverFromItsScratchCheckpoint) {
  Fixture f("resume");
  fs::path c = write_case(f.dir, "p01", {{"solver", {{"steps", 4}}}});
  RunOptions o = f.opts();
  o.to = stage_index("particles");
  ASSERT_FALSE(f.run(c, o).failed());
  // A solver killed after its step-3 checkpoint, and a dead staging folder.
  o.from = o.to = stage_index("solver");
  fs::path killed = write_case(f.dir, "p01", {{"solver", {{"steps", 4}, {"die_after_step", 3}}}});
  ASSERT_TRUE(f.run(killed, o).failed());
  ASSERT_TRUE(fs::exists(f.out / "p01/solver.scratch/checkpoint.txt"));
  fs::create_directories(f.out / "p01/solver.partial-999999999-0");
  c = write_case(f.dir, "p01", {{"solver", {{"steps", 4}}}});
  CaseOutcome r = f.run(c, o);
  ASSERT_FALSE(r.failed()) << r.error;
  auto m = Manifest::read(f.out / "p01/solver");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->summary.value("resumed_from_step", -1), 3);
  EXPECT_FALSE(fs::exists(f.out / "p01/solver.scratch"));
  EXPECT_FALSE(fs::exists(f.out / "p01/solver.partial-999999999-0"));
  bool said = false;
  for (const auto& l : f.lines)
    said = said || l.find("resuming from the checkpoint") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(PipeRunCase, AnUnreadableCaseFailsWithoutOutput) {
  Fixture f("unreadable");
  std::ofstream(f.dir / "bad.json") << "{\"id\": \"p01\", \"scenario\": \"Tricuspid valve\"}";
  CaseOutcome r = f.run(f.dir / "bad.json");
  EXPECT_TRUE(r.failed());
  EXPECT_NE(r.error.find("scenario: 'Tricuspid valve'"), std::string::npos) << r.error;
  EXPECT_FALSE(fs::exists(f.out));
  // a scenario no stage runs is the stages' to refuse: the first stage's check, before any runs
  std::ofstream(f.dir / "other.json") << "{\"id\": \"p02\", \"scenario\": \"tricuspid\"}";
  CaseOutcome o = f.run(f.dir / "other.json");
  EXPECT_TRUE(o.failed());
  EXPECT_NE(o.error.find("segmentation: "), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("scenario: 'tricuspid' is not one of mitral_structural, aortic_fsi"),
            std::string::npos)
      << o.error;
  EXPECT_FALSE(fs::exists(f.out / "p02" / "segmentation"));
}

TEST(PipeRunCase, ThreadsAreSharedBetweenJobs) {
  EXPECT_EQ(threads_per_job(16, 4), 4);
  EXPECT_EQ(threads_per_job(3, 2), 1);
  EXPECT_EQ(threads_per_job(2, 8), 1);
  EXPECT_GE(threads_per_job(0, 1), 1);
}

TEST(PipeRunCase, ACaseMayDeclareItsLastStage) {
  Fixture f("last_stage");
  fs::path c = write_case(
      f.dir, "p01", {{"pipeline", {{"last_stage", "particles"}, {"reason", "no buffers yet"}}}});
  CaseOutcome r = f.run(c);
  EXPECT_FALSE(r.failed()) << r.error;
  EXPECT_EQ(outcomes(r), (V{"segmentation=ran", "particles=ran", "solver=not_requested",
                            "metrics=not_requested", "report=not_requested"}));
  EXPECT_FALSE(fs::exists(f.out / "p01" / "solver"));
  bool said = false;
  for (const auto& l : f.lines)
    said = said || l == "p01: solver: not run (the case stops after particles: no buffers yet)";
  EXPECT_TRUE(said);
  fs::path bad = write_case(f.dir, "p02", {{"pipeline", {{"last_stage", "postprocess"}}}});
  r = f.run(bad);
  EXPECT_TRUE(r.failed());
  EXPECT_NE(r.error.find("pipeline.last_stage: \"postprocess\" is not one of"), std::string::npos)
      << r.error;
}

TEST(PipeRunCase, ABadSectionStopsTheCaseBeforeAnyStageRuns) {
  Fixture f("check_first");
  fs::path c = write_case(f.dir, "p01", {{"metrics", {{"threshold_kPa", -5}}}});
  CaseOutcome r = f.run(c);
  ASSERT_TRUE(r.failed());
  EXPECT_EQ(outcomes(r), (V{"segmentation=not_run", "particles=not_run", "solver=not_run",
                            "metrics=failed", "report=not_run"}));
  EXPECT_NE(
      r.error.find("metrics: valvesph-metrics: error: " + c.string() + ": metrics.threshold_kPa: "),
      std::string::npos)
      << r.error;
  for (const auto& s : stages()) EXPECT_FALSE(fs::exists(f.out / "p01" / s.name)) << s.name;
  EXPECT_EQ(outcome(f.out / "p01", "metrics"), "failed");
  // --to stops before metrics: the case file is still checked as a whole.
  RunOptions o = f.opts();
  o.to = stage_index("particles");
  EXPECT_TRUE(f.run(c, o).failed());
  EXPECT_FALSE(fs::exists(f.out / "p01/segmentation"));
  // A stage after the case's own last stage is not checked: the case never runs it.
  write_case(f.dir, "p01",
             {{"metrics", {{"threshold_kPa", -5}}}, {"pipeline", {{"last_stage", "particles"}}}});
  r = f.run(c);
  EXPECT_FALSE(r.failed()) << r.error;
}

TEST(PipeRunCase, ACaseIdThatIsTheDriversOwnFolderIsRefused) {
  Fixture f("reserved_run");
  for (const char* id : {"cohort", "Logs"}) {
    fs::path c = write_case(f.dir, id);
    CaseOutcome r = f.run(c);
    EXPECT_TRUE(r.failed());
    EXPECT_NE(r.error.find(c.string() + ": id: '" + id + "' is reserved (OUT/"), std::string::npos)
        << r.error;
  }
  EXPECT_FALSE(fs::exists(f.out));
}
