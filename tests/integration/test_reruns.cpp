// One case, fake stages: what a parameter change reruns, seen in the manifests' timestamps.
#include <gtest/gtest.h>

#include "integration_util.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

using V = std::vector<std::string>;

TEST(PipelineReruns, OnlyWhatDependsOnAChangeReruns) {
  fs::path d = fresh_dir("it_reruns");
  fs::path bin = fake_bin(d), out = d / "out";
  fs::path c = write_case(d, "p01");
  const std::string run = q(driver()) + " --bin " + q(bin) + " run " + q(c) + " --out " + q(out) +
                          " --threads 1 --quiet";
  ASSERT_EQ(sh(run).rc, 0);
  auto m0 = manifests(out / "p01");
  for (const auto& [stage, text] : m0) ASSERT_FALSE(text.empty()) << stage;

  next_second();
  Shell r = sh(run);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(changed(m0, manifests(out / "p01")), V{}) << "changing nothing must rerun nothing";

  next_second();
  write_case(d, "p01", {{"metrics", {{"threshold_kPa", 75}}}});
  ASSERT_EQ(sh(run).rc, 0);
  auto m1 = manifests(out / "p01");
  EXPECT_EQ(changed(m0, m1), (V{"metrics", "report"}));
  EXPECT_GT(start_of(m1["metrics"]), start_of(m0["metrics"]));
  EXPECT_EQ(start_of(m1["solver"]), start_of(m0["solver"]));

  next_second();
  write_case(d, "p01",
             {{"metrics", {{"threshold_kPa", 75}}}, {"particles", {{"spacing_mm", 0.7}}}});
  ASSERT_EQ(sh(run).rc, 0);
  auto m2 = manifests(out / "p01");
  EXPECT_EQ(changed(m1, m2), (V{"particles", "solver", "metrics", "report"}));
  for (const char* s : {"particles", "solver", "metrics", "report"})
    EXPECT_GT(start_of(m2[s]), start_of(m1[s])) << s;

  r = sh(q(driver()) + " --bin " + q(bin) + " status " + q(out));
  EXPECT_EQ(r.out.find("stale"), std::string::npos) << r.out;
  fs::remove_all(d);
}

// Stage manifests key their inputs relative to the stage folder (core input_key), so a moved
// output folder is still up to date for the stages and for status.
TEST(PipelineReruns, AMovedOutputFolderRerunsNothing) {
  fs::path d = fresh_dir("it_moved");
  fs::path bin = fake_bin(d);
  fs::path c = write_case(d, "p01");
  auto run = [&](const fs::path& out) {
    return sh(q(driver()) + " --bin " + q(bin) + " run " + q(c) + " --out " + q(out) +
              " --threads 1 --quiet");
  };
  ASSERT_EQ(run(d / "out").rc, 0);
  auto m0 = manifests(d / "out/p01");
  fs::rename(d / "out", d / "moved");
  next_second();
  Shell r = run(d / "moved");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(changed(m0, manifests(d / "moved/p01")), V{}) << r.out;
  r = sh(q(driver()) + " --bin " + q(bin) + " status " + q(d / "moved"));
  EXPECT_EQ(r.out.find("stale"), std::string::npos) << r.out;
  fs::remove_all(d);
}
