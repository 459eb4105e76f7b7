#include <gtest/gtest.h>

#include "pipeline_test_util.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/pipelines/batch.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

struct Cohort {
  fs::path dir, bin, out, csv;
  explicit Cohort(const std::string& name, const std::set<std::string>& absent = {})
      : dir(fresh_dir(name)), bin(fake_bin(dir, absent)), out(dir / "out"), csv(dir / "c.csv") {
    write_case(dir, "p01");
    write_case(dir, "p02", {}, "aortic_fsi");
    write_case(dir, "p03", {{"particles", {{"spacing_mm", 0.001}}}});  // below the minimum
    std::ofstream(csv) << "case\np01.json\np02.json\np03.json\n";
  }
  ~Cohort() { fs::remove_all(dir); }
  BatchResult run(int jobs = 2, int row = 0) {
    BatchOptions o;
    o.run.bin_dir = bin;
    o.jobs = jobs;
    o.total_threads = 2;
    o.row = row;
    return run_batch(csv, out, o, [](const std::string&) {});
  }
  std::string error(int jobs = 2) {
    try {
      run(jobs);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
};

}  // namespace

TEST(PipeBatch, OneFailingCaseNeverStopsTheOthers) {
  Cohort c("batch_fail");
  BatchResult r = c.run();
  EXPECT_EQ(r.done, 2);
  EXPECT_EQ(r.failed, 1);
  EXPECT_EQ(r.skipped, 0);
  EXPECT_TRUE(fs::exists(c.out / "p01/report/manifest.json"));
  EXPECT_TRUE(fs::exists(c.out / "p02/report/manifest.json"));
  EXPECT_FALSE(fs::exists(c.out / "p03/particles"));
  std::string s = format_summary(r);
  EXPECT_NE(s.find("3 cases: 2 done, 0 skipped, 1 failed"), std::string::npos) << s;
  EXPECT_NE(s.find("  failed   p03: particles: valvesph-particles: error: "), std::string::npos)
      << s;
  EXPECT_NE(s.find("spacing_mm"), std::string::npos) << s;
  EXPECT_NE(s.find("  done     p01: ran segmentation, particles, solver, metrics, report"),
            std::string::npos)
      << s;
  // Each case ran with its share of the two cores.
  auto m = Manifest::read(c.out / "p01/solver");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->summary.value("threads", 0), 1);
  // Fixed and rerun: only the fixed case runs.
  write_case(c.dir, "p03");
  r = c.run();
  EXPECT_EQ(r.done, 1);
  EXPECT_EQ(r.skipped, 2);
  EXPECT_EQ(r.failed, 0);
  EXPECT_EQ(outcome(c.out / "p01", "segmentation"), "skipped");
  EXPECT_EQ(outcome(c.out / "p03", "report"), "ran");
}

TEST(PipeBatch, RowSelectsOneCase) {
  Cohort c("batch_row");
  BatchResult r = c.run(1, 2);
  ASSERT_EQ(r.cases.size(), 1u);
  EXPECT_EQ(r.cases[0].case_id, "p02");
  EXPECT_FALSE(fs::exists(c.out / "p01"));
  EXPECT_NE(c.error(0).find("--jobs: 0 must be at least 1"), std::string::npos);
  try {
    c.run(1, 4);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("row 4 requested, the cohort has 3 cases"),
              std::string::npos);
  }
}

TEST(PipeBatch, BadInputTouchesNothing) {
  Cohort c("batch_bad");
  std::ofstream(c.csv) << "case\np01.json\np09.json\n";
  EXPECT_NE(c.error().find(":3: " + (c.dir / "p09.json").string() + ": case file does not exist"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(c.out));
  fs::copy_file(c.dir / "p01.json", c.dir / "p01_copy.json");
  std::ofstream(c.csv) << "case\np01.json\np01_copy.json\n";
  EXPECT_NE(c.error().find("case id 'p01'"), std::string::npos);
  EXPECT_FALSE(fs::exists(c.out));
  std::ofstream(c.csv) << "case\np01.json\np02.json\n";
  std::ofstream(c.out) << "a file";
  EXPECT_EQ(c.error(), c.out.string() + ": output folder exists and is not a folder");
  fs::remove(c.out);
  fs::create_directories(c.out);
  fs::remove(c.bin / "valvesph-metrics");
  EXPECT_NE(c.error().find("valvesph-metrics: stage executable not found"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(c.out));
}

TEST(PipeBatch, ACaseIdThatIsTheDriversOwnFolderIsRefused) {
  Cohort c("batch_reserved");
  fs::path bad = write_case(c.dir, "cohort");
  std::ofstream(c.csv) << "case\np01.json\ncohort.json\n";
  EXPECT_EQ(c.error(), c.csv.string() + ":3: " + bad.string() +
                           ": id: 'cohort' is reserved (OUT/cohort/ holds the cohort tables); "
                           "choose another case id");
  EXPECT_FALSE(fs::exists(c.out));
  bad = write_case(c.dir, "logs");
  std::ofstream(c.csv) << "case\nlogs.json\n";
  EXPECT_NE(c.error().find(bad.string() + ": id: 'logs' is reserved (OUT/logs/"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(c.out));
}
