// The pipeline on the real stage executables of this build (VALVESPH_BIN_DIR): the phantom end
// to end, what a parameter change reruns, a real-data case (the solver stopped and resumed:
// test_solver_stop_resume.cpp). Each test runs the stages that are built and says which are
// not; it skips when none is.
#include <gtest/gtest.h>

#include <cstdlib>

#include "../shared_data.hpp"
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
    j["solver"]["time"]["duration"] = duration_s;
    j["solver"]["time"]["output_interval"] = duration_s / 4 * 1e3;  // ms
    j["solver"]["structure"]["mass_scaling"] = 100.0;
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

TEST(PipelineRealStages, RealDataCase) {
  fs::path c = fs::path(VALVESPH_SOURCE_DIR) / "examples/mitral_008/case.json";
  VALVESPH_NEED_SHARED(fs::path(VALVESPH_SHARED_DIR) / "data/mitral/mv_3dtee_008_gt.nii.gz");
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
