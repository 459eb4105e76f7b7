#include <gtest/gtest.h>

#include "pipeline_test_util.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/pipelines/run_case.hpp"
#include "valvesph/pipelines/status.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

std::vector<std::string> states(const CaseStatus& c) {
  std::vector<std::string> v;
  for (const auto& s : c.stages) v.push_back(s.stage + "=" + s.state);
  return v;
}

const StageStatus& of(const CaseStatus& c, const std::string& stage) {
  for (const auto& s : c.stages)
    if (s.stage == stage) return s;
  throw std::runtime_error("no stage " + stage);
}

using V = std::vector<std::string>;

struct Fixture {
  fs::path dir, bin, out;
  explicit Fixture(const std::string& name, const std::set<std::string>& absent = {})
      : dir(fresh_dir(name)), bin(fake_bin(dir, absent)), out(dir / "out") {}
  ~Fixture() { fs::remove_all(dir); }
  CaseOutcome run(const fs::path& c, bool stop_at_unavailable = false) {
    RunOptions o;
    o.bin_dir = bin;
    o.stop_at_unavailable = stop_at_unavailable;
    return run_case(c, out, o, [](const std::string&) {});
  }
};

}  // namespace

TEST(PipeStatus, DoneThenStaleWithTheReason) {
  Fixture f("status_stale");
  fs::path c = write_case(f.dir, "p01");
  ASSERT_FALSE(f.run(c).failed());
  CaseStatus s = case_status(f.out / "p01");
  EXPECT_EQ(states(s), (V{"segmentation=done", "particles=done", "solver=done", "metrics=done",
                          "report=done"}));
  EXPECT_EQ(s.case_file, c);
  write_case(f.dir, "p01", {{"metrics", {{"threshold_kPa", 70}}}});
  s = case_status(f.out / "p01");
  EXPECT_EQ(states(s), (V{"segmentation=done", "particles=done", "solver=done", "metrics=stale",
                          "report=stale"}));
  EXPECT_EQ(of(s, "metrics").detail, "case file changed: metrics");
  EXPECT_EQ(of(s, "report").detail, "upstream stage metrics is not done");
  // The description is not configuration.
  write_case(f.dir, "p01", {{"description", "edited"}});
  EXPECT_EQ(of(case_status(f.out / "p01"), "metrics").state, "done");
  // A hand-edited output makes its stage and everything after it stale.
  std::ofstream(f.out / "p01/particles/particles.txt") << "edited\n";
  s = case_status(f.out / "p01");
  EXPECT_EQ(of(s, "particles").detail, "output modified: particles.txt");
  EXPECT_EQ(of(s, "solver").state, "stale");
  EXPECT_NE(of(s, "solver").detail.find("input changed: "), std::string::npos);
}

TEST(PipeStatus, FailedWithTheErrorAndMissingAfter) {
  Fixture f("status_failed");
  fs::path c = write_case(f.dir, "p01", {{"solver", {{"fail", true}}}});
  ASSERT_TRUE(f.run(c).failed());
  CaseStatus s = case_status(f.out / "p01");
  EXPECT_EQ(states(s), (V{"segmentation=done", "particles=done", "solver=failed", "metrics=missing",
                          "report=missing"}));
  EXPECT_NE(of(s, "solver").detail.find("solver.fail: the case asks this stage to fail"),
            std::string::npos);
  EXPECT_NE(of(s, "solver").detail.find("(log: logs/solver.log)"), std::string::npos);
  // Fixed and rerun: the failure is gone.
  write_case(f.dir, "p01");
  ASSERT_FALSE(f.run(c).failed());
  EXPECT_EQ(of(case_status(f.out / "p01"), "solver").state, "done");
}

TEST(PipeStatus, NotAvailableAndTheWholeTree) {
  Fixture f("status_tree", {"metrics", "report"});
  f.run(write_case(f.dir, "p01"), true);
  f.run(write_case(f.dir, "p02"), true);
  fs::create_directories(f.out / "cohort");  // not a case folder
  auto all = tree_status(f.out);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].case_id, "p01");
  EXPECT_EQ(states(all[1]), (V{"segmentation=done", "particles=done", "solver=done",
                               "metrics=not_available", "report=missing"}));
  std::string table = format_status(all);
  EXPECT_NE(table.find("p02  (" + (f.dir / "p02.json").string() + ")"), std::string::npos);
  EXPECT_NE(table.find("metrics       not_available  "), std::string::npos) << table;
  EXPECT_THROW(tree_status(f.dir / "nowhere"), Error);
}

TEST(PipeStatus, AMovedOutputFolderIsStillDone) {
  Fixture f("status_moved");
  fs::path c = write_case(f.dir, "p01");
  ASSERT_FALSE(f.run(c).failed());
  fs::rename(f.out, f.dir / "moved");
  EXPECT_EQ(
      states(case_status(f.dir / "moved/p01")),
      (V{"segmentation=done", "particles=done", "solver=done", "metrics=done", "report=done"}));
  // Still judged by content: an edited output there makes the stages after it stale.
  std::ofstream(f.dir / "moved/p01/particles/particles.txt") << "edited\n";
  CaseStatus s = case_status(f.dir / "moved/p01");
  EXPECT_EQ(of(s, "solver").detail,
            "input changed: " + (f.dir / "moved/p01/particles/particles.txt").string());
}
