// The valvesph command line: exit codes, one-line errors, status and demo output.
#include <gtest/gtest.h>
#include <signal.h>

#include "pipeline_test_util.hpp"
#include "valvesph/pipelines/case_lock.hpp"

using namespace vsph::pipe::test;

namespace {

struct Cli {
  fs::path dir, bin;
  explicit Cli(const std::string& name, const std::set<std::string>& absent = {})
      : dir(fresh_dir(name)), bin(fake_bin(dir, absent)) {}
  ~Cli() { fs::remove_all(dir); }
  Shell operator()(const std::string& args) const {
    return sh(q(driver()) + " --bin " + q(bin) + " " + args);
  }
};

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// A child process that holds the case folder's lock until it is killed; returns its pid once it
// holds the lock (or -1).
pid_t hold_lock(const fs::path& case_dir) {
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    try {
      vsph::pipe::CaseLock lock(case_dir);
      (void)!::write(fds[1], "y", 1);
      for (;;) ::pause();
    } catch (...) {
      ::_exit(1);
    }
  }
  ::close(fds[1]);
  char c = 0;
  bool held = pid > 0 && ::read(fds[0], &c, 1) == 1;
  ::close(fds[0]);
  return held ? pid : -1;
}

}  // namespace

TEST(PipeCli, UsageErrorsExitTwo) {
  Cli cli("cli_usage");
  EXPECT_EQ(cli("").rc, 2);
  EXPECT_EQ(cli("run").rc, 2);
  EXPECT_EQ(cli("frobnicate").rc, 2);
  EXPECT_EQ(cli("--help").rc, 0);
}

TEST(PipeCli, RunStatusAndBadInput) {
  Cli cli("cli_run");
  fs::path c = write_case(cli.dir, "p01");
  fs::path out = cli.dir / "out";
  Shell r = cli("run " + q(c) + " --out " + q(out) + " --threads 1 --quiet");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("p01: report: ran in"), std::string::npos) << r.out;
  r = cli("status " + q(out));
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("  report        done           "), std::string::npos) << r.out;
  r = cli("run " + q(c) + " --out " + q(out) + " --only metrics --to report");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.out, "valvesph: error: --only cannot be combined with --from or --to\n");
  r = cli("run " + q(c) + " --out " + q(out) + " --from report --to solver");
  EXPECT_EQ(r.out, "valvesph: error: --from report comes after --to solver\n");
  r = cli("run " + q(c) + " --out " + q(out) + " --only mesh");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  // A bad case file, an output folder that is a file or cannot be made: nothing written.
  r = cli("run " + q(cli.dir / "none.json") + " --out " + q(cli.dir / "out2"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.out, "valvesph: error: " + (cli.dir / "none.json").string() +
                       ": case file does not exist\n");
  EXPECT_FALSE(fs::exists(cli.dir / "out2"));
  std::ofstream(cli.dir / "file") << "x";
  r = cli("run " + q(c) + " --out " + q(cli.dir / "file"));
  EXPECT_EQ(r.out, "valvesph: error: " + (cli.dir / "file").string() +
                       ": output folder exists and is not a folder\n");
  r = cli("run " + q(c) + " --out " + q(cli.dir / "file/sub"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("cannot create the output folder"), std::string::npos) << r.out;
  if (::geteuid() != 0) {
    fs::create_directories(cli.dir / "ro");
    fs::permissions(cli.dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    r = cli("run " + q(c) + " --out " + q(cli.dir / "ro"));
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.out.find("output folder is not writable"), std::string::npos) << r.out;
    fs::permissions(cli.dir / "ro", fs::perms::owner_all);
  } else {
    std::cout << "[ note ] running as root: the read-only output folder case is not checked\n";
  }
}

TEST(PipeCli, AFailingStageIsOneLineAndExitsOne) {
  Cli cli("cli_fail");
  fs::path c = write_case(cli.dir, "p01", {{"metrics", {{"threshold_kPa", -5}}}});
  Shell r = cli("run " + q(c) + " --out " + q(cli.dir / "out") + " --quiet");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("valvesph: error: p01: metrics: valvesph-metrics: error: " + c.string() +
                       ": metrics.threshold_kPa: "),
            std::string::npos)
      << r.out;
}

TEST(PipeCli, AMissingStageExecutableIsAnErrorBeforeAnythingRuns) {
  Cli cli("cli_missing", {"solver"});
  fs::path c = write_case(cli.dir, "p01");
  Shell r = cli("run " + q(c) + " --out " + q(cli.dir / "out"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.out, "valvesph: error: " + (cli.bin / "valvesph-solve").string() +
                       ": stage executable not found (stage solver is not built; --to particles "
                       "runs the stages before it)\n");
  EXPECT_FALSE(fs::exists(cli.dir / "out/p01"));
  EXPECT_EQ(cli("run " + q(c) + " --out " + q(cli.dir / "out") + " --to particles").rc, 0);
}

TEST(PipeCli, DemoRunsWhatIsBuiltAndSaysWhereOutputsAre) {
  Cli cli("cli_demo", {"metrics", "report"});
  fs::path out = cli.dir / "demo";
  Shell r = cli("demo --out " + q(out) + " --threads 1");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("valvesph demo: outputs in " + out.string() + "/"), std::string::npos);
  EXPECT_NE(r.out.find("    solver: " + (out / "mitral_phantom/solver").string() + "/"),
            std::string::npos)
      << r.out;
  // The aorta phantom runs through the solver too (open boundaries).
  EXPECT_NE(r.out.find("    solver: " + (out / "aorta_phantom/solver").string() + "/"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("    metrics: not available"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "mitral_phantom/solver/manifest.json"));
  EXPECT_TRUE(fs::exists(out / "aorta_phantom/solver/manifest.json"));
}

TEST(PipeCli, BatchSummaryAndExitCode) {
  Cli cli("cli_batch");
  write_case(cli.dir, "p01");
  write_case(cli.dir, "p02", {{"report", {{"fail", true}}}});
  std::ofstream(cli.dir / "c.csv") << "case\np01.json\np02.json\n";
  Shell r = cli("batch " + q(cli.dir / "c.csv") + " --out " + q(cli.dir / "out") + " --jobs 2");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("2 cases: 1 done, 0 skipped, 1 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cohort tables: " + (cli.dir / "out/cohort").string() +
                       "/ (1 of this cohort's cases have a report)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(read_text(cli.dir / "out/cohort/cohort_long.csv").find("p02"), std::string::npos);
  write_case(cli.dir, "p02");
  r = cli("batch " + q(cli.dir / "c.csv") + " --out " + q(cli.dir / "out") + " --jobs 2");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("2 cases: 1 done, 1 skipped, 0 failed"), std::string::npos) << r.out;
  EXPECT_NE(read_text(cli.dir / "out/cohort/cohort_long.csv").find("p02,"), std::string::npos);
  // A batch that stops before the report says that the cohort tables need finished reports.
  r = cli("batch " + q(cli.dir / "c.csv") + " --out " + q(cli.dir / "out") + " --to particles");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("cohort tables: not made: the cohort tables need finished reports and "
                       "this batch stopped at particles (run it to report, then `valvesph "
                       "cohort`)\n"),
            std::string::npos)
      << r.out;
  r = cli("cohort " + q(cli.dir / "c.csv") + " --out " + q(cli.dir / "out"));
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("(2 of this cohort's cases have a report)"), std::string::npos) << r.out;
}

TEST(PipeCli, ALockedCaseIsRefusedWithTheHoldersPidUntilItDies) {
  Cli cli("cli_lock");
  fs::path c = write_case(cli.dir, "p01");
  fs::path out = cli.dir / "out";
  std::ofstream(cli.dir / "c.csv") << "case\np01.json\n";
  fs::create_directories(out / "p01");
  const pid_t holder = hold_lock(out / "p01");
  ASSERT_GT(holder, 0);
  const std::string refusal = (out / "p01").string() +
                              ": case folder in use by another valvesph run (pid " +
                              std::to_string(holder) + "); wait for it to finish or stop it";
  Shell r = cli("run " + q(c) + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("valvesph: error: p01: " + refusal + "\n"), std::string::npos) << r.out;
  r = cli("batch " + q(cli.dir / "c.csv") + " --out " + q(out));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("  failed   p01: " + refusal + "\n"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "p01/segmentation"));
  ::kill(holder, SIGKILL);
  ::waitpid(holder, nullptr, 0);
  r = cli("run " + q(c) + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.rc, 0) << r.out;
}

TEST(PipeCli, AFailedRecordWriteIsShownAfterTheStagesError) {
  Cli cli("cli_record");
  fs::path c = write_case(cli.dir, "p01", {{"solver", {{"fail", true}, {"block_record", true}}}});
  fs::path out = cli.dir / "out";
  Shell r = cli("run " + q(c) + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.rc, 1);
  auto stage_error = r.out.find(
      "valvesph: error: p01: solver: valvesph-solve: error: solver.fail: the case asks this stage "
      "to fail\n");
  ASSERT_NE(stage_error, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("valvesph: error: p01: pipeline record not updated: " +
                           (out / "p01/pipeline.json").string() + ": ",
                       stage_error),
            std::string::npos)
      << r.out;
  // Without a stage error the failed write is the error.
  write_case(cli.dir, "p02", {{"report", {{"block_record", true}}}});
  r = cli("run " + q(cli.dir / "p02.json") + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("valvesph: error: p02: pipeline record not updated: "), std::string::npos)
      << r.out;
}

TEST(PipeCli, ACorruptManifestIsReportedForItsCaseAndTheSummaryPrinted) {
  Cli cli("cli_corrupt");
  write_case(cli.dir, "p01");
  write_case(cli.dir, "p02");
  fs::path out = cli.dir / "out";
  std::ofstream(cli.dir / "c.csv") << "case\np01.json\np02.json\n";
  const std::string batch = "batch " + q(cli.dir / "c.csv") + " --out " + q(out);
  ASSERT_EQ(cli(batch).rc, 0);
  // p02's report reruns (its manifest is unreadable) and fails, leaving the corrupt manifest.
  std::ofstream(out / "p02/report/manifest.json") << "{";
  write_case(cli.dir, "p02", {{"report", {{"fail", true}}}});
  fs::remove_all(out / "cohort");
  Shell r = cli(batch);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("2 cases: 0 done, 1 skipped, 1 failed"), std::string::npos) << r.out;
  const std::string tables = "cohort tables: " + (out / "cohort").string() +
                             "/ (1 of this cohort's cases have a report; report manifest "
                             "unreadable: p02)\n";
  EXPECT_NE(r.out.find(tables), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("p02: cohort: " + (out / "p02/report/manifest.json").string()),
            std::string::npos)
      << r.out;
  EXPECT_NE(read_text(out / "cohort/cohort_long.csv").find("p01,"), std::string::npos);
  r = cli("cohort " + q(cli.dir / "c.csv") + " --out " + q(out));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find(tables), std::string::npos) << r.out;
}

TEST(PipeCli, OutOfRangeNumbersAndAFileForAFolderAreOneLineErrors) {
  Cli cli("cli_ranges");
  fs::path c = write_case(cli.dir, "p01");
  std::ofstream(cli.dir / "c.csv") << "case\np01.json\n";
  const std::string run = "run " + q(c) + " --out " + q(cli.dir / "out");
  const std::string batch = "batch " + q(cli.dir / "c.csv") + " --out " + q(cli.dir / "out");
  const std::vector<std::pair<std::string, std::string>> cases{
      {run + " --threads -5", "--threads: -5 is out of range (0 or more; 0: all cores)"},
      {run + " --threads two", "--threads: 'two' is not a whole number"},
      {"demo --out " + q(cli.dir / "out") + " --threads -1",
       "--threads: -1 is out of range (0 or more; 0: all cores)"},
      {batch + " --jobs 0", "--jobs: 0 is out of range (1 or more)"},
      {batch + " --threads -5", "--threads: -5 is out of range (0 or more; 0: all cores)"},
      {batch + " --row -2", "--row: -2 is out of range (0 or more; 0: every row)"},
  };
  for (const auto& [args, error] : cases) {
    Shell r = cli(args);
    EXPECT_EQ(r.rc, 2) << args;
    EXPECT_EQ(r.out, "valvesph: error: " + error + " (see --help)\n") << args;
  }
  EXPECT_FALSE(fs::exists(cli.dir / "out"));
  Shell r = cli("status " + q(c));
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.out, "valvesph: error: " + c.string() +
                       ": not a folder (status takes the --out folder of run or batch)\n");
  r = cli("status " + q(cli.dir / "none"));
  EXPECT_EQ(r.out,
            "valvesph: error: " + (cli.dir / "none").string() + ": output folder does not exist\n");
}

TEST(PipeCli, ACaseIdThatIsTheDriversOwnFolderIsOneLineAndWritesNothing) {
  Cli cli("cli_reserved");
  fs::path c = write_case(cli.dir, "cohort");
  Shell r = cli("run " + q(c) + " --out " + q(cli.dir / "out"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.out, "valvesph: error: " + c.string() +
                       ": id: 'cohort' is reserved (OUT/cohort/ holds the cohort tables); choose "
                       "another case id\n");
  EXPECT_FALSE(fs::exists(cli.dir / "out"));
}
