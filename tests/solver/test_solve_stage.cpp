// valvesph-solve end to end on a tiny water tank (scenario aortic_fsi with gravity): results.h5
// + results.xdmf + checkpoint.h5 with WSS on the walls, --resume continuing a finished run, or
// a run stopped by SIGTERM or SIGKILL, gives bit-identical results to the uninterrupted run,
// bad input gives one-line errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../signal_run.hpp"
#include "particles_stage_dir.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/core/results.hpp"

namespace fs = std::filesystem;

namespace {

fs::path work() {
  fs::path d = fs::temp_directory_path() / ("vsph_solve_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A particles folder: a 6 x 6 x 6 block of water in a closed box of wall particles.
fs::path particles(const fs::path& root) {
  const double dp = 0.01;
  vsph::ParticleSet set;
  set.attributes["spacing"] = dp;
  set.attributes["smoothing_length"] = 1.4 * dp;
  std::vector<double> fl, wl;
  for (int k = -3; k < 12; ++k)
    for (int j = -3; j < 9; ++j)
      for (int i = -3; i < 9; ++i) {
        bool inside = i >= 0 && i < 6 && j >= 0 && j < 6 && k >= 0;
        double p[3] = {(i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp};
        if (inside && k < 6) fl.insert(fl.end(), p, p + 3);
        if (!inside) wl.insert(wl.end(), p, p + 3);
      }
  auto& f = set.add_body("fluid", "fluid", fl.size() / 3);
  f.add("position", 3, "m").real = fl;
  std::vector<double> m(fl.size() / 3, 1000 * dp * dp * dp);
  f.add("mass", 1, "kg").real = m;
  set.add_body("wall", "boundary", wl.size() / 3).add("position", 3, "m").real = wl;
  fs::path dir = root / "particles";
  return vsph::testing::write_particles_stage(dir, set);
}

fs::path write_case(const fs::path& root, const std::string& name, double end,
                    const std::string& extra = "") {
  fs::path c = root / (name + ".json");
  std::ofstream(c) << R"({"id": "tank", "scenario": "aortic_fsi", "solver": {
    "time": {"duration": )"
                   << end << R"(, "output_interval": 10, "checkpoint_interval": 0.02},
    "fluid": {"density": 1000, "viscosity": 1, "max_speed": 1.0, "gravity": [0, 0, -9.81],
              "turbulence": "none", "density_diffusion": "fourtakas2019")"
                   << extra << R"(}}})";
  return c;
}

int solve(const std::string& args) {
  std::string cmd = std::string(VALVESPH_BIN_DIR) +
                    "/valvesph-solve --threads 1 --log-level "
                    "error " +
                    args + " > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0 ? 0 : 1;
}

// The last steps of two results files hold the same numbers.
void expect_same_last_step(const fs::path& a_file, const fs::path& b_file) {
  vsph::ResultsReader a(a_file), b(b_file);
  ASSERT_EQ(a.steps(), b.steps());
  const auto x = a.step(a.steps() - 1), y = b.step(b.steps() - 1);
  for (const char* body : {"fluid", "wall"})
    for (const auto& f : x.body(body).fields) {
      EXPECT_EQ(f.real, y.body(body).at(f.name).real) << body << "." << f.name;
      EXPECT_EQ(f.ints, y.body(body).at(f.name).ints) << body << "." << f.name;
    }
}

// What a run killed after its checkpoint at the end of `finished` leaves in OUT.scratch: that
// checkpoint, the results so far and the run's identity (its manifest, status "checkpoint").
void leave_killed_run(const fs::path& finished, const fs::path& out) {
  fs::path s = out;
  s += ".scratch";
  fs::create_directories(s);
  fs::copy_file(finished / "checkpoint.h5", s / "checkpoint.h5");
  fs::copy_file(finished / "results.h5", s / "results.h5");
  vsph::Manifest m = *vsph::Manifest::read(finished);
  m.status = "checkpoint";
  std::ofstream(s / "identity.json") << m.to_json().dump(2);
}

}  // namespace

TEST(SolveStage, AResumeAfterTheCaseChangedOrWithABrokenCheckpointStartsAnew) {
  fs::path root = work() / "stale";
  fs::path in = particles(root);
  const std::string in_arg = " --in " + in.string() + " --out ";
  const std::string visc = R"(, "viscosity": 2)";
  ASSERT_EQ(solve("--case " + write_case(root, "half", 0.02).string() + in_arg +
                  (root / "half").string()),
            0);
  ASSERT_EQ(solve("--case " + write_case(root, "full", 0.04).string() + in_arg +
                  (root / "full").string()),
            0);
  ASSERT_EQ(solve("--case " + write_case(root, "visc", 0.04, visc).string() + in_arg +
                  (root / "visc").string()),
            0);
  // Killed at 0.02 s, then the viscosity edited: the checkpoint is not continued (it was
  // before: the mixed run was recorded under the new configuration).
  leave_killed_run(root / "half", root / "edited");
  ASSERT_EQ(solve("--case " + write_case(root, "edited", 0.04, visc).string() + in_arg +
                  (root / "edited").string() + " --resume"),
            0);
  expect_same_last_step(root / "visc" / "results.h5", root / "edited" / "results.h5");
  // The same case resumes (a longer end time continues a shorter run).
  leave_killed_run(root / "half", root / "same");
  ASSERT_EQ(solve("--case " + write_case(root, "same", 0.04).string() + in_arg +
                  (root / "same").string() + " --resume"),
            0);
  expect_same_last_step(root / "full" / "results.h5", root / "same" / "results.h5");
  // A checkpoint cut short (a full disk): discarded with a warning, the run starts anew.
  leave_killed_run(root / "half", root / "cut");
  const fs::path ck = root / "cut.scratch" / "checkpoint.h5";
  fs::resize_file(ck, fs::file_size(ck) / 2);
  ASSERT_EQ(solve("--case " + write_case(root, "cut", 0.04).string() + in_arg +
                  (root / "cut").string() + " --resume"),
            0);
  expect_same_last_step(root / "full" / "results.h5", root / "cut" / "results.h5");
  EXPECT_FALSE(fs::exists(root / "cut.scratch"));
  fs::remove_all(root);
}

// A write the disk refuses (a file-size limit here: the same failing write() as a full disk,
// where HDF5 1.10 used to crash at exit and hide the error) is one line naming the file and the
// system's reason, exit status 1, no output folder; the next run, with room, works.
TEST(SolveStage, AFailedWriteNamesTheFileAndTheNextRunWorks) {
  fs::path root = work() / "full";
  fs::path in = particles(root);
  const std::string args = " --case " + write_case(root, "full", 0.04).string() + " --in " +
                           in.string() + " --out " + (root / "out").string();
  const std::string cmd = "bash -c \"trap '' XFSZ; ulimit -f 48; " + std::string(VALVESPH_BIN_DIR) +
                          "/valvesph-solve --threads 1 --log-level error" + args + "\" 2> " +
                          (root / "err.txt").string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  std::ifstream e(root / "err.txt");
  const std::string err((std::istreambuf_iterator<char>(e)), {});
  EXPECT_NE(err.find(".h5"), std::string::npos) << err;
  EXPECT_NE(err.find("File too large"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;  // the error alone
  EXPECT_FALSE(fs::exists(root / "out"));
  ASSERT_EQ(solve(args + " --resume"), 0);
  EXPECT_EQ(vsph::ResultsReader(root / "out" / "results.h5").steps(), 5u);
  fs::remove_all(root);
}

TEST(SolveStage, RunsResumesIdenticallyAndRejectsBadInput) {
  fs::path root = work();
  fs::path in = particles(root);
  // Uninterrupted run to 0.04 s.
  ASSERT_EQ(solve("--case " + write_case(root, "full", 0.04).string() + " --in " + in.string() +
                  " --out " + (root / "full").string()),
            0);
  for (const char* f : {"results.h5", "results.xdmf", "checkpoint.h5", "manifest.json"})
    EXPECT_TRUE(fs::exists(root / "full" / f)) << f;
  vsph::ResultsReader a(root / "full" / "results.h5");
  ASSERT_EQ(a.steps(), 5u);
  auto last = a.step(4);
  EXPECT_TRUE(last.body("wall").has("wss"));
  EXPECT_TRUE(last.body("fluid").has("pressure"));
  EXPECT_FALSE(last.body("fluid").has("wss"));
  // The same run in two parts: to 0.02 s, then resumed to 0.04 s.
  fs::path part = root / "part";
  ASSERT_EQ(solve("--case " + write_case(root, "half", 0.02).string() + " --in " + in.string() +
                  " --out " + part.string()),
            0);
  ASSERT_EQ(solve("--case " + write_case(root, "full2", 0.04).string() + " --in " + in.string() +
                  " --out " + part.string() + " --resume"),
            0);
  vsph::ResultsReader b(part / "results.h5");
  ASSERT_EQ(b.steps(), a.steps());
  for (size_t k = 0; k < a.steps(); ++k) EXPECT_EQ(a.times()[k], b.times()[k]);
  auto last_b = b.step(4);
  for (const char* body : {"fluid", "wall"})
    for (const auto& f : last.body(body).fields) {
      const auto& g = last_b.body(body).at(f.name);
      EXPECT_EQ(f.real, g.real) << body << "." << f.name;
      EXPECT_EQ(f.ints, g.ints) << body << "." << f.name;
    }
  // Bad input: unknown key, unknown term, missing --in; no output folder is left.
  EXPECT_NE(solve("--case " + write_case(root, "bad1", 0.01, R"(, "colour": 1)").string() +
                  " --in " + in.string() + " --out " + (root / "bad1").string()),
            0);
  EXPECT_NE(
      solve("--case " + write_case(root, "bad2", 0.01, R"(, "density_diffusion": "x")").string() +
            " --in " + in.string() + " --out " + (root / "bad2").string()),
      0);
  EXPECT_NE(solve("--case " + write_case(root, "bad3", 0.01).string() + " --out " +
                  (root / "bad3").string()),
            0);
  EXPECT_FALSE(fs::exists(root / "bad1"));
  EXPECT_FALSE(fs::exists(root / "bad3"));
  fs::remove_all(root);
}

// Stopped mid-run (SIGTERM: the solver saves a checkpoint at the step it is in, says so and
// exits 128 + 15; SIGKILL: its last periodic checkpoint), then run again with --resume to an
// end time set from the checkpoint the stop left: the results equal an uninterrupted run to
// that end time. Deterministic: the stopped run's end time (100 s) is never reached, the stop
// comes once the first periodic checkpoint exists.
void stop_and_resume(int sig) {
  fs::path root = work() / ("stop" + std::to_string(sig));
  fs::path in = particles(root);
  const fs::path out = root / "stopped", log = root / "stopped.log";
  const fs::path ckpt = root / "stopped.scratch" / "checkpoint.h5";
  const int rc = vsph::testing::run_and_signal_when(
      {std::string(VALVESPH_BIN_DIR) + "/valvesph-solve", "--threads", "1", "--case",
       write_case(root, "long", 100.0).string(), "--in", in.string(), "--out", out.string()},
      log, [&] { return fs::is_regular_file(ckpt); }, sig);
  std::ifstream l(log);
  const std::string said((std::istreambuf_iterator<char>(l)), {});
  ASSERT_EQ(rc, 128 + sig) << said;
  if (sig == SIGTERM) EXPECT_NE(said.find("interrupted by SIGTERM at t = "), std::string::npos);
  ASSERT_TRUE(fs::is_regular_file(ckpt)) << said;
  const double t = vsph::read_particles_file(ckpt).attributes.at("checkpoint").at("time");
  const double end = t + 0.03;
  ASSERT_EQ(solve("--case " + write_case(root, "end", end).string() + " --in " + in.string() +
                  " --out " + out.string() + " --resume"),
            0);
  ASSERT_EQ(solve("--case " + write_case(root, "whole", end).string() + " --in " + in.string() +
                  " --out " + (root / "whole").string()),
            0);
  vsph::ResultsReader a(root / "whole" / "results.h5"), b(out / "results.h5");
  ASSERT_GE(a.steps(), 3u);
  EXPECT_EQ(a.times(), b.times());
  expect_same_last_step(root / "whole" / "results.h5", out / "results.h5");
  fs::remove_all(root);
}

TEST(SolveStage, StoppedBySigtermResumesToTheSameResults) { stop_and_resume(SIGTERM); }

TEST(SolveStage, KilledResumesToTheSameResults) { stop_and_resume(SIGKILL); }
