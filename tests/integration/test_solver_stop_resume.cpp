// The real solver, run by the driver on the mitral phantom, stopped mid-run and resumed: the
// continued results must equal an uninterrupted run's, value for value (h5diff). The fluid
// solver's stop and resume: tests/solver/test_solve_stage.cpp. Deterministic by construction: the
// stopped run is given an end time it cannot reach before the stop, the stop comes once its scratch
// folder holds a checkpoint newer than the first, and the end time of both the resumed and the
// reference run is set from the time of the checkpoint the stop left (end time is a key a resume
// may change). SIGTERM (a batch system's time limit, Ctrl-C): the solver saves a checkpoint at the
// step it is in, says so in one line and exits 128 + 15. SIGKILL: nothing is saved at the stop; the
// rerun continues the last checkpoint (or, if the kill tore the results file, starts anew):
// either way the results must be the same.
#include <gtest/gtest.h>

#include "../signal_run.hpp"
#include "integration_util.hpp"
#include "valvesph/core/particles.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

const double kInterval = 0.002;  // checkpoint and output interval of these runs (s)

// Sets the run's duration after the cycle start and short intervals.
void set_length(const fs::path& c, double length) {
  edit_json(c, [&](json& j) {
    j["solver"]["time"]["checkpoint_interval"] = kInterval;
    j["solver"]["time"]["duration"] = length;
    j["solver"]["time"]["output_interval"] = kInterval * 1e3;  // ms
  });
}

struct Stopped {
  int driver_rc = -1;
  std::string log;         // the driver's stdout and stderr
  double checkpoint = -1;  // time of the checkpoint in the scratch folder (s)
  double start = 0;        // the cycle start, where the results begin (s)
};

// Runs the driver on `c` into `out` up to the solver, sends `sig` to the solver once its
// scratch folder holds a checkpoint newer than its first, and waits for the driver.
Stopped run_and_stop(const fs::path& c, const fs::path& out, const std::string& id, int sig) {
  Stopped r;
  const fs::path scratch = out / id / "solver.scratch", log = out.string() + ".log";
  r.driver_rc = vsph::testing::run_and_signal_when(
      {driver(), "run", c.string(), "--out", out.string(), "--to", "solver", "--threads", "1"}, log,
      vsph::testing::rewritten(scratch / "checkpoint.h5"), sig, "valvesph-solve");
  r.log = read_text(log);
  if (!fs::is_regular_file(scratch / "checkpoint.h5")) return r;
  const ParticleSet cp = read_particles_file(scratch / "checkpoint.h5");
  const json& valve = cp.attributes.at("checkpoint").at("models").at("mitral_valve");
  r.checkpoint = valve.at("time");
  r.start = valve.at("start_time");
  return r;
}

void stop_and_resume(const std::string& id, int sig) {
  fs::path d = fresh_dir("stop_" + id + "_" + std::to_string(sig));
  fs::path ex = copy_examples(d), c = ex / id / "case.json";
  set_length(c, 10.0);  // far more than the few seconds it runs before the stop
  // The stages before the solver first, so that only the solver runs when the stop comes.
  Shell pre = sh(q(driver()) + " run " + q(c) + " --out " + q(d / "stopped") +
                 " --to particles --threads 2 --quiet");
  ASSERT_EQ(pre.rc, 0) << pre.out;
  Stopped s = run_and_stop(c, d / "stopped", id, sig);
  ASSERT_NE(s.driver_rc, 0) << s.log;
  ASSERT_GT(s.checkpoint, s.start) << "no checkpoint after the first:\n" << s.log;
  if (sig == SIGTERM)
    EXPECT_NE(s.log.find("interrupted by SIGTERM at t = "), std::string::npos) << s.log;
  // Both runs end two intervals after the checkpoint the stop left.
  const double length = (s.checkpoint - s.start) + 2 * kInterval;
  set_length(c, length);
  Shell resumed =
      sh(q(driver()) + " run " + q(c) + " --out " + q(d / "stopped") + " --to solver --threads 1");
  ASSERT_EQ(resumed.rc, 0) << resumed.out;
  const bool continued = resumed.out.find("resuming from the checkpoint") != std::string::npos;
  if (sig == SIGTERM) EXPECT_TRUE(continued) << resumed.out;
  std::cout << "[ note ] " << id << ": stopped with its checkpoint at t = " << s.checkpoint
            << " s, " << (continued ? "continued from it" : "started anew") << "\n";
  Shell whole = sh(q(driver()) + " run " + q(c) + " --out " + q(d / "whole") +
                   " --to particles --threads 2 --quiet");
  ASSERT_EQ(whole.rc, 0) << whole.out;
  whole = sh(q(driver()) + " run " + q(c) + " --out " + q(d / "whole") +
             " --to solver --threads 1 --quiet");
  ASSERT_EQ(whole.rc, 0) << whole.out;
  Shell diff = sh("h5diff " + q(d / "whole" / id / "solver/results.h5") + " " +
                  q(d / "stopped" / id / "solver/results.h5"));
  EXPECT_EQ(diff.rc, 0) << diff.out.substr(0, 2000);
  fs::remove_all(d);
}

}  // namespace

TEST(SolverStopResume, MitralStoppedBySigtermContinuesToTheSameResults) {
  stop_and_resume("mitral_phantom", SIGTERM);
}

TEST(SolverStopResume, MitralKilledContinuesToTheSameResults) {
  stop_and_resume("mitral_phantom", SIGKILL);
}
