// run_process: what a child prints and how it ends, as the driver and the report record it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "valvesph/core/process.hpp"

using namespace vsph;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("vsph_process_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(Process, ReadsSkipNoticeErrorLineAndSignals) {
  fs::path d = fresh_dir("process");
  std::vector<std::string> echoed;
  ProcessResult r =
      run_process({"/bin/sh", "-c", "echo 'x: /a is up to date, skipped'"}, d / "a.log",
                  {.echo = [&](const std::string& l) { echoed.push_back(l); }});
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.skipped);
  EXPECT_EQ(echoed, std::vector<std::string>{"x: /a is up to date, skipped"});
  EXPECT_EQ(read_text(d / "a.log"), "x: /a is up to date, skipped\n");

  r = run_process(
      {"/bin/sh", "-c", "echo working; echo 'tool: error: bad key' >&2; echo more; exit 1"},
      d / "b.log");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(r.skipped);
  EXPECT_EQ(r.error, "tool: error: bad key");

  r = run_process({"/bin/sh", "-c", "printf 'progress 10%%\\rlast words'; exit 3"}, d / "c.log");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.error, "last words");

  r = run_process({"/bin/sh", "-c", "exit 4"}, d / "d.log");
  EXPECT_EQ(r.error, "sh: exited with status 4 and printed nothing");

  r = run_process({"/bin/sh", "-c", "kill -9 $$"}, d / "e.log");
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_EQ(r.signal, 9);
  EXPECT_EQ(r.error, "sh: killed by signal 9 (Killed)");

  r = run_process({(d / "missing").string()}, d / "f.log");
  EXPECT_EQ(r.exit_code, 127);
  EXPECT_EQ(r.error, (d / "missing").string() + ": error: cannot execute");
  fs::remove_all(d);
}

TEST(Process, StagesGetPassiveOpenMpWaitUnlessTheUserChose) {
  fs::path d = fresh_dir("process_omp");
  const char* before = std::getenv("OMP_WAIT_POLICY");
  const std::string saved = before ? before : "";
  ::unsetenv("OMP_WAIT_POLICY");
  ProcessResult r = run_process({"/bin/sh", "-c", "echo \"policy=$OMP_WAIT_POLICY\""}, d / "a.log");
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(read_text(d / "a.log"), "policy=passive\n");
  ::setenv("OMP_WAIT_POLICY", "active", 1);
  r = run_process({"/bin/sh", "-c", "echo \"policy=$OMP_WAIT_POLICY\""}, d / "b.log");
  EXPECT_EQ(read_text(d / "b.log"), "policy=active\n");
  if (before)
    ::setenv("OMP_WAIT_POLICY", saved.c_str(), 1);
  else
    ::unsetenv("OMP_WAIT_POLICY");
}

TEST(Process, TimeoutKillsTheGroupAndTheLogCanGrow) {
  fs::path d = fresh_dir("process_timeout");
  // The child's own child sleeps on: the whole process group goes at the deadline.
  ProcessResult r = run_process({"/bin/sh", "-c", "echo first; sleep 30 & sleep 30"}, d / "a.log",
                                {.append_log = true, .timeout_s = 1});
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.ok());
  EXPECT_LT(r.wall_s, 10.0);
  EXPECT_EQ(r.error, "sh: ran past 1 s");
  r = run_process({"/bin/sh", "-c", "echo second"}, d / "a.log",
                  {.append_log = true, .timeout_s = 5});
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(read_text(d / "a.log"), "first\nsecond\n");
  fs::remove_all(d);
}

TEST(Process, KeptDescriptorAloneReachesTheChild) {
  fs::path d = fresh_dir("process_fd");
  int kept = ::open((d / "lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  int other = ::open((d / "other").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  ASSERT_GE(kept, 0);
  ASSERT_GE(other, 0);
  const std::string probe = "for f in " + std::to_string(kept) + " " + std::to_string(other) +
                            "; do [ -e /proc/$$/fd/$f ] && echo open || echo closed; done";
  ProcessResult r = run_process({"/bin/sh", "-c", probe}, d / "a.log", {.keep_fd = kept});
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(read_text(d / "a.log"), "open\nclosed\n");
  EXPECT_NE(::fcntl(kept, F_GETFD) & FD_CLOEXEC, 0);  // the parent's copy stays close-on-exec
  ::close(kept);
  ::close(other);
  fs::remove_all(d);
}
