// The stage life cycle around checkpoints and output folders (issue "No wrong result without an
// error"): a checkpoint is continued only by a run with the same tool, configuration (but the
// keys a spec declares, such as the end time) and inputs; --force and a run without --resume
// discard it; --out must be this stage's folder; input keys survive moving the folders.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/stage.hpp"

using namespace vsph;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("vsph_scratch_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// What the last run of the toy stage found in its scratch folder; whether the next one dies.
bool found_checkpoint = false;
bool killed = false;

// A resumable toy stage: continues "checkpoint.txt" in its scratch folder when it exists and
// fails when `killed` is set, as a killed run does, leaving the checkpoint behind.
StageSpec resumable_stage() {
  auto s = Schema::make("toy");
  s->number("gain", "1", 1, 0, 10, "a parameter the result depends on");
  s->number("end", "1", 1, 0, 10, "how far to run (a longer run continues a shorter one)");
  StageSpec spec;
  spec.stage = "toy";
  spec.tool = "valvesph-toy";
  spec.purpose = "a resumable toy stage";
  spec.scenarios = {"aortic_fsi"};
  spec.sections = {{"solver", s}};
  spec.supports_resume = true;
  spec.resume_ignores = {"/solver/end"};
  spec.run = [](StageContext& ctx) {
    found_checkpoint = ctx.resume && fs::exists(ctx.scratch / "checkpoint.txt");
    fs::create_directories(ctx.scratch);
    ctx.mark_checkpoint_dir(ctx.scratch);
    std::ofstream(ctx.scratch / "checkpoint.txt") << "state";
    VSPH_CHECK(!killed, "killed");
    std::ofstream(ctx.out / "out.txt") << "done";
  };
  return spec;
}

int call(const StageSpec& spec, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStderr();
  const int rc = run_stage(static_cast<int>(argv.size()), argv.data(), spec);
  testing::internal::GetCapturedStderr();
  return rc;
}

struct Toy {
  fs::path dir;
  StageSpec spec = resumable_stage();
  int kill(const std::string& solver) {
    killed = true;
    const int rc = run(solver, {"--force"});
    killed = false;
    return rc;
  }
  int run(const std::string& solver, const std::vector<std::string>& flags = {}) {
    std::ofstream(dir / "case.json")
        << R"({"id": "p01", "scenario": "aortic_fsi", "solver": )" << solver << "}";
    std::vector<std::string> a{"x",
                               "--case",
                               (dir / "case.json").string(),
                               "--out",
                               (dir / "out" / "toy").string(),
                               "--log-level",
                               "error"};
    a.insert(a.end(), flags.begin(), flags.end());
    return call(spec, a);
  }
  fs::path scratch() const { return dir / "out" / "toy.scratch"; }
};

}  // namespace

TEST(StageScratch, ACheckpointIsContinuedOnlyByTheRunThatMadeIt) {
  Toy t{fresh_dir("identity")};
  // Killed, then resumed with the same configuration: the checkpoint is continued.
  EXPECT_EQ(t.kill(R"({"gain": 2})"), 1);
  ASSERT_TRUE(fs::exists(t.scratch() / "identity.json"));
  EXPECT_EQ(t.run(R"({"gain": 2})", {"--resume"}), 0);
  EXPECT_TRUE(found_checkpoint);
  EXPECT_FALSE(fs::exists(t.scratch()));  // removed on success
  // Killed, then the case edited: the old checkpoint is discarded, the run starts anew.
  EXPECT_EQ(t.kill(R"({"gain": 2})"), 1);
  EXPECT_EQ(t.run(R"({"gain": 3})", {"--resume"}), 0);
  EXPECT_FALSE(found_checkpoint);
  // Only the declared keys may change: a longer run continues a shorter one's checkpoint.
  EXPECT_EQ(t.kill(R"({"gain": 2, "end": 1})"), 1);
  EXPECT_EQ(t.run(R"({"gain": 2, "end": 5})", {"--resume"}), 0);
  EXPECT_TRUE(found_checkpoint);
  EXPECT_EQ(t.kill(R"({"gain": 2, "end": 1})"), 1);
  EXPECT_EQ(t.run(R"({"gain": 2, "end": 4})", {"--resume", "--force"}), 0);
  EXPECT_FALSE(found_checkpoint);  // --force: never continued
  fs::remove_all(t.dir);
}

TEST(StageScratch, AnUnidentifiedOrBrokenCheckpointIsDiscarded) {
  Toy t{fresh_dir("broken")};
  EXPECT_EQ(t.kill(R"({})"), 1);
  fs::remove(t.scratch() / "identity.json");  // made by an older version: no identity
  EXPECT_EQ(t.run("{}", {"--resume"}), 0);
  EXPECT_FALSE(found_checkpoint);
  EXPECT_EQ(t.kill(R"({})"), 1);
  std::ofstream(t.scratch() / "identity.json") << "{\"stage\": ";  // cut short
  EXPECT_EQ(t.run("{}", {"--resume"}), 0);
  EXPECT_FALSE(found_checkpoint);
  // A run without --resume never continues a checkpoint it finds.
  EXPECT_EQ(t.kill(R"({})"), 1);
  EXPECT_EQ(t.run("{}"), 0);
  EXPECT_FALSE(found_checkpoint);
  fs::remove_all(t.dir);
}

TEST(StageScratch, OutMustBeThisStagesFolder) {
  Toy t{fresh_dir("foreign")};
  // A folder of the user's: kept, one-line error.
  fs::create_directories(t.dir / "out" / "toy");
  std::ofstream(t.dir / "out" / "toy" / "thesis.tex") << "years of work";
  std::ofstream(t.dir / "case.json") << R"({"id": "p01", "scenario": "aortic_fsi"})";
  const std::vector<std::string> args{"x", "--case", (t.dir / "case.json").string(), "--out",
                                      (t.dir / "out" / "toy").string()};
  std::vector<char*> argv;
  auto copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_stage(int(argv.size()), argv.data(), t.spec), 1);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("holds no manifest.json of a valvesph stage"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(t.dir / "out" / "toy" / "thesis.tex"));
  // Another stage's folder: kept, the error names that stage.
  fs::remove(t.dir / "out" / "toy" / "thesis.tex");
  Manifest m;
  m.stage = "segmentation";
  m.tool_version = "x";
  m.status = "ok";
  m.write(t.dir / "out" / "toy");
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_stage(int(argv.size()), argv.data(), t.spec), 1);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("holds the output of stage segmentation"), std::string::npos) << err;
  EXPECT_EQ(Manifest::read(t.dir / "out" / "toy")->stage, "segmentation");
  fs::remove_all(t.dir);
}

TEST(StageScratch, ThreadsOutOfRangeIsAUsageError) {
  Toy t{fresh_dir("threads")};
  EXPECT_EQ(t.run("{}", {"--threads", "-5"}), 2);
  EXPECT_FALSE(fs::exists(t.dir / "out"));
  fs::remove_all(t.dir);
}

TEST(StageScratch, InputKeysAreTheSameWhereverTheFoldersAre) {
  const fs::path a = "/data/run1/p01/particles", b = "/elsewhere/p01/particles";
  EXPECT_EQ(input_key("/data/run1/p01/segmentation/lumen.vtp", a, "/cases/p01.json", true),
            "../segmentation/lumen.vtp");
  EXPECT_EQ(input_key("/elsewhere/p01/segmentation/lumen.vtp", b, "/cases/p01.json", true),
            "../segmentation/lumen.vtp");
  EXPECT_EQ(input_key("/cases/data/p01.nii.gz", a, "/cases/p01.json", false),
            "case:data/p01.nii.gz");
  EXPECT_EQ(input_path("../segmentation/lumen.vtp", b, "/cases/p01.json"),
            fs::path("/elsewhere/p01/segmentation/lumen.vtp"));
  EXPECT_EQ(input_path("case:data/p01.nii.gz", b, "/cases/p01.json"),
            fs::path("/cases/data/p01.nii.gz"));
}

TEST(StageScratch, AFailedAllocationIsASentence) {
  EXPECT_EQ(error_text(std::bad_alloc()).rfind("out of memory: ", 0), 0u);
  EXPECT_EQ(error_text(Error("case.json: id: required string")), "case.json: id: required string");
}
