// The pipeline on the real stage executables of this build (VALVESPH_BIN_DIR): the phantom end
// to end, what a parameter change reruns, kill -9 during the solver, a real-data case. Each
// test runs the stages that are built and says which are not; it skips when none is.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "integration_util.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

const fs::path kBin = VALVESPH_BIN_DIR;

// How many stages, from segmentation on, are built here; prints the ones that are not.
std::size_t built_stages() {
  std::size_t n = 0;
  while (n < stages().size() && !stage_executable(kBin, stages()[n]).empty()) ++n;
  if (n < stages().size())
    std::cout << "[ note ] " << stages()[n].tool << " is not built in " << kBin.string()
              << ": running "
              << (n == 0   ? std::string("nothing")
                  : n == 1 ? std::string("segmentation only")
                           : "segmentation to " + stages()[n - 1].name)
              << "\n";
  return n;
}

std::string run_cmd(const fs::path& c, const fs::path& out, std::size_t n) {
  return q(driver()) + " run " + q(c) + " --out " + q(out) + " --to " + stages()[n - 1].name +
         " --threads 2 --quiet";
}

// A numeric parameter of a stage's resolved configuration whose name contains `part`.
std::string numeric_key(const fs::path& stage_dir, const std::string& section,
                        const std::string& part) {
  auto m = Manifest::read(stage_dir);
  if (!m || !m->config.contains(section)) return "";
  for (const auto& [k, v] : m->config[section].items())
    if (v.is_number() && k.find(part) != std::string::npos) return k;
  return "";
}

std::vector<std::string> ran(const fs::path& case_dir, std::size_t n) {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n; ++i)
    if (outcome(case_dir, stages()[i].name) == "ran") v.push_back(stages()[i].name);
  return v;
}

// The driver logic, not the physics, is under test: keep each solve to a few milliseconds of
// simulated time so the whole test stays within CI's budget.
void shorten_solve(const fs::path& c, double duration_s) {
  edit_json(c, [&](json& j) {
    if (j["scenario"] != "mitral_structural") return;
    json& s = j["solver"]["structure"];
    s.erase("cycles");
    s["duration"] = duration_s;
    s["output_interval"] = duration_s / 4;
    s["mass_scaling"] = 100.0;
  });
}

}  // namespace

TEST(PipelineRealStages, PhantomEndToEndAndReruns) {
  const std::size_t n = built_stages();
  if (n == 0)
    GTEST_SKIP() << "valvesph-segment is not built in " << kBin << ": no real stage to run";
  fs::path d = fresh_dir("real_phantom");
  fs::path ex = copy_examples(d);
  fs::path c = ex / "mitral_phantom/case.json", out = d / "out", cd = out / "mitral_phantom";
  shorten_solve(c, 0.01);
  Shell r = sh(run_cmd(c, out, n));
  ASSERT_EQ(r.rc, 0) << r.out;
  for (std::size_t i = 0; i < n; ++i) {
    auto m = Manifest::read(cd / stages()[i].name);
    ASSERT_TRUE(m) << stages()[i].name;
    EXPECT_EQ(m->status, "ok");
  }
  auto m0 = manifests(cd);

  r = sh(run_cmd(c, out, n));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(ran(cd, n), std::vector<std::string>{}) << "changing nothing must rerun nothing";
  EXPECT_EQ(changed(m0, manifests(cd)), std::vector<std::string>{});

  if (n >= 4) {
    std::string key = numeric_key(cd / "metrics", "metrics", "threshold");
    if (key.empty()) {
      std::cout << "[ note ] the metrics stage declares no numeric *threshold* parameter\n";
    } else {
      next_second();
      double v = Manifest::read(cd / "metrics")->config["metrics"][key].get<double>();
      edit_json(c, [&](json& j) { j["metrics"][key] = v == 0 ? 0.5 : v * 1.1; });
      r = sh(run_cmd(c, out, n));
      ASSERT_EQ(r.rc, 0) << r.out;
      // The report reruns only if the metrics' results changed (inputs are hashed by content).
      auto results = [](const std::string& manifest) {
        json outs = json::parse(manifest)["outputs"];
        outs.erase("log.txt");
        return outs;
      };
      std::vector<std::string> expect{"metrics"};
      if (n == 5 && results(m0["metrics"]) != results(manifests(cd)["metrics"]))
        expect.push_back("report");
      EXPECT_EQ(ran(cd, n), expect) << "changed metrics." << key;
      EXPECT_EQ(changed(m0, manifests(cd)), expect);
    }
  }
  if (n >= 2) {
    std::string key = numeric_key(cd / "particles", "particles", "spacing");
    ASSERT_FALSE(key.empty()) << "the particles stage records no spacing parameter";
    next_second();
    auto before = manifests(cd);
    double v = Manifest::read(cd / "particles")->config["particles"][key].get<double>();
    edit_json(c, [&](json& j) { j["particles"][key] = v * 1.1; });
    r = sh(run_cmd(c, out, n));
    ASSERT_EQ(r.rc, 0) << r.out;
    std::vector<std::string> expect;
    for (std::size_t i = 1; i < n; ++i) expect.push_back(stages()[i].name);
    EXPECT_EQ(ran(cd, n), expect) << "changed particles." << key;
    EXPECT_EQ(changed(before, manifests(cd)), expect);
  }
  fs::remove_all(d);
}

TEST(PipelineRealStages, AKilledSolverResumesAndMatches) {
  const std::size_t n = built_stages();
  if (n < 3) GTEST_SKIP() << "valvesph-solve (or a stage before it) is not built in " << kBin;
  if (sh("h5diff --version").rc != 0) GTEST_SKIP() << "h5diff (hdf5-tools) is not installed";
  fs::path d = fresh_dir("real_kill");
  fs::path ex = copy_examples(d);
  fs::path c = ex / "mitral_phantom/case.json";
  shorten_solve(c, 0.02);
  // Uninterrupted reference first (it also tells how long the solver takes).
  auto t0 = std::chrono::steady_clock::now();
  Shell r = sh(q(driver()) + " run " + q(c) + " --out " + q(d / "whole") +
               " --to solver --threads 1 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  // Keep CI bounded: a long phantom solve is checked on demand only.
  const double solve_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (solve_s > 90 && !std::getenv("VALVESPH_LONG_TESTS")) {
    fs::remove_all(d);
    GTEST_SKIP() << "the phantom solve took " << solve_s
                 << " s; set VALVESPH_LONG_TESTS=1 to kill and resume it";
  }
  const fs::path out = d / "killed", scratch = out / "mitral_phantom/solver.scratch";
  pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::execl(driver().c_str(), driver().c_str(), "run", c.c_str(), "--out", out.c_str(), "--to",
            "solver", "--threads", "1", "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  // Kill once the solver has written a checkpoint into its scratch folder.
  bool seen = false;
  for (int i = 0; i < 6000 && !seen; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::error_code ec;
    seen = fs::is_directory(scratch) && !fs::is_empty(scratch, ec);
    int st;
    if (::waitpid(pid, &st, WNOHANG) == pid) break;
  }
  if (!seen) {
    ::kill(-pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    GTEST_SKIP() << "the solver finished without leaving a checkpoint in " << scratch
                 << " (too short a run to kill it mid-way)";
  }
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  r = sh(q(driver()) + " run " + q(c) + " --out " + q(out) + " --to solver --threads 1");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("resuming from the checkpoint"), std::string::npos) << r.out;
  // Same results as the uninterrupted run: h5diff compares every dataset value.
  r = sh("h5diff " + q(d / "whole/mitral_phantom/solver/results.h5") + " " +
         q(out / "mitral_phantom/solver/results.h5"));
  EXPECT_EQ(r.rc, 0) << r.out.substr(0, 2000);
  fs::remove_all(d);
}

TEST(PipelineRealStages, RealDataCase) {
  fs::path c = fs::path(VALVESPH_SOURCE_DIR) / "examples/mitral_008/case.json";
  if (!fs::exists(fs::path(VALVESPH_SHARED_DIR) / "data/mitral/mv_3dtee_008_gt.nii.gz"))
    GTEST_SKIP() << VALVESPH_SHARED_DIR << "/data is absent: no real-data case to run";
  const std::size_t n = built_stages();
  if (n == 0) GTEST_SKIP() << "valvesph-segment is not built in " << kBin;
  fs::path d = fresh_dir("real_data");
  // A copy of the example with its label map path made absolute and a short solve.
  fs::path copy = d / "mitral_008.json";
  fs::copy_file(c, copy);
  edit_json(copy, [&](json& j) {
    j["inputs"]["label_map"] =
        (c.parent_path() / j["inputs"]["label_map"].get<std::string>()).lexically_normal().string();
  });
  shorten_solve(copy, 0.004);
  c = copy;
  Shell r = sh(run_cmd(c, d / "out", n));
  ASSERT_EQ(r.rc, 0) << r.out;
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(outcome(d / "out/mitral_008", stages()[i].name), "ran") << stages()[i].name;
  r = sh(q(driver()) + " status " + q(d / "out"));
  EXPECT_NE(r.out.find("mitral_008"), std::string::npos) << r.out;
  fs::remove_all(d);
}
