#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/stage.hpp"

using namespace vsph;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("vsph_stage_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int runs = 0;

StageSpec toy_stage() {
  auto s = Schema::make("toy");
  s->number("threshold_kPa", "kPa", 50, 0, 1000, "contact threshold");
  StageSpec spec;
  spec.stage = "toy";
  spec.tool = "valvesph-toy";
  spec.purpose = "a toy stage for tests";
  spec.scenarios = {"mitral_structural", "aortic_fsi"};
  spec.sections = {{"metrics", s}};
  spec.case_inputs = [](const Case& c, const std::map<std::string, Config>&) {
    return std::vector<fs::path>{c.resolve("input.txt")};
  };
  spec.run = [](StageContext& ctx) {
    ++runs;
    VSPH_CHECK(ctx.section("metrics").si("threshold_kPa") != 666e3, "metrics.threshold_kPa: bad");
    std::ofstream(ctx.out / "out.txt") << ctx.section("metrics").si("threshold_kPa");
    ctx.summary["wrote"] = 1;
  };
  return spec;
}

int call(const StageSpec& spec, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return run_stage(static_cast<int>(argv.size()), argv.data(), spec);
}

}  // namespace

TEST(Case, TopLevelValidation) {
  fs::path d = fresh_dir("case");
  auto write_case = [&](const std::string& text) {
    std::ofstream(d / "case.json") << text;
    return d / "case.json";
  };
  Case c = load_case(write_case(R"({"id": "p01", "scenario": "aortic_fsi", "inputs": {}})"));
  EXPECT_EQ(c.id, "p01");
  EXPECT_EQ(c.resolve("data/x.stl"), d / "data/x.stl");
  EXPECT_EQ(c.resolve("/abs/x.stl"), fs::path("/abs/x.stl"));
  auto msg = [&](const std::string& text) {
    try {
      load_case(write_case(text));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string f = (d / "case.json").string();
  EXPECT_EQ(msg(R"({"id": "p01", "scenario": "aortic_fsi", "solvr": {}})"), f + ": solvr: unknown key");
  EXPECT_EQ(msg(R"({"id": "p 01", "scenario": "aortic_fsi"})"),
            f + ": id: 'p 01' must be 1-64 letters, digits, '_' or '-'");
  EXPECT_EQ(msg(R"({"id": "p01", "scenario": "Tricuspid valve"})"),
            f + ": scenario: 'Tricuspid valve' is not a scenario name (lower case, digits, '_')");
  EXPECT_EQ(msg(R"({"id": "p01", "scenario": "tricuspid"})"), "");  // the stages say (below)
  EXPECT_NE(msg(R"({"id": "p01", )").find("invalid JSON"), std::string::npos);
  EXPECT_NE(msg("").find("invalid JSON"), std::string::npos);
  // Issue 32: each error of the file names it; a deep or odd value is refused before any echo.
  EXPECT_EQ(msg(R"({"id": "p01", "scenario": "aortic_fsi", "particles": {"spacing_mm": 1e400}})"),
            f + ": invalid JSON: number overflow parsing '1e400'");
  EXPECT_EQ(msg(R"({"id": "p01", "scenario": "aortic_fsi", "particles": {"x": )" +
                std::string(50000, '[') + std::string(50000, ']') + "}}"),
            f + ": invalid JSON: nested deeper than 64 levels");
  EXPECT_EQ(msg(R"({"id": "p01", "scenario": "aortic_fsi", "description": [[1]]})"),
            f + ": description: expected a string");
  fs::remove_all(d);
}

TEST(Stage, RunsSkipsAndRerunsOnChange) {
  fs::path d = fresh_dir("run");
  std::ofstream(d / "input.txt") << "data";
  std::ofstream(d / "case.json") << R"({"id": "p01", "scenario": "mitral_structural",
                                         "metrics": {"threshold_kPa": 40}})";
  StageSpec spec = toy_stage();
  const std::string out = (d / "out" / "p01" / "toy").string();
  runs = 0;
  EXPECT_EQ(call(spec, {"x", "--case", (d / "case.json").string(), "--out", out}), 0);
  EXPECT_EQ(runs, 1);
  auto m = Manifest::read(out);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->status, "ok");
  EXPECT_EQ(m->config["metrics"]["threshold_kPa"], 40.0);
  EXPECT_EQ(m->outputs.count("out.txt"), 1u);
  EXPECT_EQ(m->outputs.count("log.txt"), 1u);
  EXPECT_EQ(m->summary["wrote"], 1);
  EXPECT_EQ(call(spec, {"x", "--case", (d / "case.json").string(), "--out", out}), 0);
  EXPECT_EQ(runs, 1);  // skipped
  EXPECT_EQ(call(spec, {"x", "--case", (d / "case.json").string(), "--out", out, "--force"}), 0);
  EXPECT_EQ(runs, 2);
  std::ofstream(d / "input.txt") << "changed";
  EXPECT_EQ(call(spec, {"x", "--case", (d / "case.json").string(), "--out", out}), 0);
  EXPECT_EQ(runs, 3);
  // a scenario the stage does not run: one line naming it and the stage's, nothing written
  std::ofstream(d / "other.json") << R"({"id": "p02", "scenario": "tricuspid"})";
  const std::string out2 = (d / "out" / "p02" / "toy").string();
  testing::internal::CaptureStderr();
  EXPECT_NE(call(spec, {"x", "--case", (d / "other.json").string(), "--out", out2}), 0);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("scenario: 'tricuspid' is not one of mitral_structural, aortic_fsi "
                     "(valvesph-toy)"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(out2));
  EXPECT_EQ(runs, 3);
  fs::remove_all(d);
}

TEST(Stage, BadInputFailsWithoutOutput) {
  fs::path d = fresh_dir("bad");
  std::ofstream(d / "input.txt") << "data";
  std::ofstream(d / "case.json") << R"({"id": "p01", "scenario": "mitral_structural",
                                         "metrics": {"threshold_kPa": 2000}})";
  StageSpec spec = toy_stage();
  const std::string out = (d / "out" / "p01" / "toy").string();
  testing::internal::CaptureStderr();
  EXPECT_EQ(call(spec, {"x", "--case", (d / "case.json").string(), "--out", out}), 1);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("metrics.threshold_kPa: 2000 is above the maximum 1000"), std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(d / "out"));
  // A failure inside the stage leaves no folder either.
  std::ofstream(d / "case.json") << R"({"id": "p01", "scenario": "mitral_structural",
                                         "metrics": {"threshold_kPa": 666}})";
  testing::internal::CaptureStderr();
  EXPECT_EQ(call(spec, {"x", "--case", (d / "case.json").string(), "--out", out}), 1);
  testing::internal::GetCapturedStderr();
  EXPECT_FALSE(fs::exists(d / "out"));
  fs::remove(d / "input.txt");
  testing::internal::CaptureStderr();
  EXPECT_EQ(call(spec, {"x", "--case", (d / "case.json").string(), "--out", out}), 1);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("input.txt: input file does not exist"), std::string::npos) << err;
  fs::remove_all(d);
}
