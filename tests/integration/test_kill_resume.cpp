// kill -9 of a run in the middle of the (fake) solver, then the same run again: it resumes from
// the solver's checkpoint and ends with the results of an uninterrupted run; a SIGTERM to the
// driver alone stops its stage.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "integration_util.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

// Starts the driver in its own process group (so the group, stage included, can be killed).
pid_t start(const std::vector<std::string>& args) {
  pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    FILE* null = std::fopen("/dev/null", "w");
    ::dup2(fileno(null), 1);
    ::dup2(fileno(null), 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  return pid;
}

int checkpoint_step(const fs::path& f) {
  std::ifstream in(f);
  int k = -1;
  in >> k;
  return k;
}

// Waits (at most 10 s) until the fake solver's checkpoint `f` is at step k; returns its step.
int wait_for_step(const fs::path& f, int k) {
  for (int i = 0; i < 400 && checkpoint_step(f) < k; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  return checkpoint_step(f);
}

}  // namespace

TEST(PipelineKillResume, AKilledSolverResumesAndMatches) {
  fs::path d = fresh_dir("it_kill");
  fs::path bin = fake_bin(d);
  fs::path c = write_case(d, "p01", {{"solver", {{"steps", 40}, {"step_ms", 50}}}});
  auto args = [&](const fs::path& out) {
    return std::vector<std::string>{driver(), "--bin",      bin.string(), "run", c.string(),
                                    "--out",  out.string(), "--threads",  "1",   "--quiet"};
  };
  fs::path out = d / "killed";
  pid_t pid = start(args(out));
  fs::path ckpt = out / "p01/solver.scratch/checkpoint.txt";
  const int at_kill = wait_for_step(ckpt, 10);
  ASSERT_GE(at_kill, 10) << "the solver never reached step 10";
  ASSERT_LT(at_kill, 40) << "the solver finished before it could be killed";
  ::kill(-pid, SIGKILL);
  int st = 0;
  ::waitpid(pid, &st, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the stage, killed with it
  EXPECT_FALSE(fs::exists(out / "p01/solver/manifest.json"));

  std::string cmd;
  for (const auto& a : args(out)) cmd += q(a) + " ";
  Shell r = sh(cmd);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("p01: solver: resuming from the checkpoint"), std::string::npos) << r.out;
  auto m = Manifest::read(out / "p01/solver");
  ASSERT_TRUE(m);
  EXPECT_GE(m->summary.value("resumed_from_step", -1), at_kill);
  EXPECT_FALSE(fs::exists(out / "p01/solver.scratch"));
  for (const auto& e : fs::directory_iterator(out / "p01"))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();

  cmd.clear();
  for (const auto& a : args(d / "whole")) cmd += q(a) + " ";
  ASSERT_EQ(sh(cmd).rc, 0);
  EXPECT_EQ(read_text(out / "p01/solver/results.txt"),
            read_text(d / "whole/p01/solver/results.txt"));
  EXPECT_EQ(read_text(out / "p01/report/report.html"),
            read_text(d / "whole/p01/report/report.html"));
  fs::remove_all(d);
}

TEST(PipelineKillResume, AStageOutlivingItsKilledDriverKeepsTheCaseLocked) {
  fs::path d = fresh_dir("it_kill_lock");
  fs::path bin = fake_bin(d);
  fs::path c = write_case(d, "p01", {{"solver", {{"steps", 60}, {"step_ms", 50}}}});
  fs::path out = d / "out";
  std::vector<std::string> args{driver(), "--bin",      bin.string(), "run", c.string(),
                                "--out",  out.string(), "--threads",  "1",   "--quiet"};
  pid_t pid = start(args);
  fs::path ckpt = out / "p01/solver.scratch/checkpoint.txt";
  wait_for_step(ckpt, 2);
  ASSERT_GE(checkpoint_step(ckpt), 2) << "the solver never started";
  ::kill(pid, SIGKILL);  // the driver only: its solver goes on, holding the case
  ::waitpid(pid, nullptr, 0);
  std::string cmd;
  for (const auto& a : args) cmd += q(a) + " ";
  Shell r = sh(cmd);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("case folder in use by a stage that valvesph pid " + std::to_string(pid) +
                       " started and that outlived it"),
            std::string::npos)
      << r.out;
  // The rest of its process group, the solver: once the kernel has dropped its lock, a run
  // (quick steps now) works.
  ::kill(-pid, SIGKILL);
  write_case(d, "p01", {{"solver", {{"steps", 400}, {"step_ms", 0}}}});
  for (int i = 0; i < 400 && (r = sh(cmd)).rc != 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::exists(out / "p01/report/manifest.json"));
  fs::remove_all(d);
}

// SIGTERM to the driver alone (not its group: `kill PID`): the driver passes it on to the
// running stage, starts nothing else and exits 128 + 15; the stage is gone (the case lock it
// held is free) and the next run resumes from the solver's checkpoint.
TEST(PipelineKillResume, ASigtermToTheDriverStopsItsStageAndTheRunResumes) {
  fs::path d = fresh_dir("it_term");
  fs::path bin = fake_bin(d);
  fs::path c = write_case(d, "p01", {{"solver", {{"steps", 60}, {"step_ms", 50}}}});
  fs::path out = d / "out";
  pid_t pid = start({driver(), "--bin", bin.string(), "run", c.string(), "--out", out.string(),
                     "--threads", "1", "--quiet"});
  fs::path ckpt = out / "p01/solver.scratch/checkpoint.txt";
  wait_for_step(ckpt, 3);
  ASSERT_GE(checkpoint_step(ckpt), 3) << "the solver never reached step 3";
  ASSERT_LT(checkpoint_step(ckpt), 60) << "the solver finished before the stop";
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int st = 0;
  ASSERT_EQ(::waitpid(pid, &st, 0), pid);
  ASSERT_TRUE(WIFEXITED(st)) << "the driver died of the signal instead of stopping its stage";
  EXPECT_EQ(WEXITSTATUS(st), 128 + SIGTERM);
  EXPECT_FALSE(fs::exists(out / "p01/solver/manifest.json"));
  EXPECT_FALSE(fs::exists(out / "p01/metrics"));  // no further stage started
  Shell r =
      sh(q(driver()) + " --bin " + q(bin) + " run " + q(c) + " --out " + q(out) + " --threads 1");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("p01: solver: resuming from the checkpoint"), std::string::npos) << r.out;
  auto m = Manifest::read(out / "p01/solver");
  ASSERT_TRUE(m);
  EXPECT_GT(m->summary.value("resumed_from_step", -1), 0);
  fs::remove_all(d);
}
