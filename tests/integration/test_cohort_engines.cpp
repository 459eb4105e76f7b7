// The example cohort on fake stages through `valvesph batch`, Snakemake and the Slurm array
// script: one broken case, reruns, and the same manifests and outputs from every engine.
#include <gtest/gtest.h>

#include "integration_util.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

const std::vector<std::string> kCases{"aorta_phantom", "mitral_phantom", "mitral_phantom_small"};

// Everything a stage folder says about its result, less what differs from run to run (times,
// log text, absolute input paths).
json result_of(const fs::path& stage_dir) {
  auto m = Manifest::read(stage_dir);
  if (!m) return json();
  json outs = m->outputs;
  outs.erase("log.txt");
  std::vector<std::string> input_hashes;
  for (const auto& [p, sha] : m->inputs)
    if (fs::path(p).filename() != "log.txt") input_hashes.push_back(sha);
  std::sort(input_hashes.begin(), input_hashes.end());
  return {{"status", m->status},
          {"tool_version", m->tool_version},
          {"config", m->config},
          {"outputs", outs},
          {"inputs", input_hashes}};
}

struct Engines {
  fs::path dir, bin, ex, csv;
  explicit Engines(const std::string& name)
      : dir(fresh_dir(name)),
        bin(fake_bin(dir)),
        ex(copy_examples(dir)),
        csv(ex / "cohort/cohort.csv") {
    fs::create_symlink(driver(), bin / "valvesph");
    // The fake stages run every stage, so any early stop the aorta example declares is lifted
    // here; a test that wants one sets it itself.
    edit_json(ex / "aorta_phantom/case.json", [](json& j) { j.erase("pipeline"); });
  }
  ~Engines() { fs::remove_all(dir); }
  Shell batch(const fs::path& out, int jobs = 2) const {
    return sh(q(bin / "valvesph") + " --bin " + q(bin) + " batch " + q(csv) + " --out " + q(out) +
              " --jobs " + std::to_string(jobs) + " --threads 2");
  }
};

}  // namespace

TEST(PipelineCohortEngines, OneBrokenCaseThenFixedAndRerun) {
  Engines e("it_broken");
  fs::path small = e.ex / "cohort/mitral_phantom_small.json";
  edit_json(small, [](json& j) { j["particles"] = {{"spacing_mm", 0.001}}; });
  fs::path out = e.dir / "out";
  Shell r = e.batch(out);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("3 cases: 2 done, 0 skipped, 1 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  failed   mitral_phantom_small: particles: valvesph-particles: error: " +
                       small.string() + ": particles.spacing_mm: "),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::exists(out / "mitral_phantom/report/report.html"));
  EXPECT_TRUE(fs::exists(out / "aorta_phantom/report/report.html"));
  EXPECT_FALSE(fs::exists(out / "mitral_phantom_small/particles"));
  Shell st = sh(q(driver()) + " status " + q(out));
  EXPECT_NE(st.out.find("  particles     failed         valvesph-particles: error: "),
            std::string::npos)
      << st.out;

  next_second();
  auto before = manifests(out / "mitral_phantom");
  edit_json(small, [](json& j) { j.erase("particles"); });
  r = e.batch(out);
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("3 cases: 1 done, 2 skipped, 0 failed"), std::string::npos) << r.out;
  // Its bad particles section was found before any stage ran, so segmentation runs now too.
  EXPECT_NE(r.out.find("  done     mitral_phantom_small: ran segmentation, particles, solver, "
                       "metrics, report"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(changed(before, manifests(out / "mitral_phantom")), std::vector<std::string>{});
}

TEST(PipelineCohortEngines, SnakemakeGivesTheSameOutputsAsBatch) {
  if (sh("snakemake --version").rc != 0)
    GTEST_SKIP() << "snakemake is not installed (scripts/install_deps.sh installs it)";
  Engines e("it_snakemake");
  // One case declares an early stop: both engines must end it after particles.
  edit_json(e.ex / "aorta_phantom/case.json",
            [](json& j) { j["pipeline"] = {{"last_stage", "particles"}}; });
  fs::path a = e.dir / "batch_out", b = e.dir / "snake_out";
  Shell r = e.batch(a);
  ASSERT_EQ(r.rc, 0) << r.out;
  const std::string snake = "cd " + q(e.dir) + " && snakemake -s " +
                            q(fs::path(VALVESPH_SOURCE_DIR) / "pipelines/Snakefile") +
                            " --cores 2 --keep-going --config cohort=" + e.csv.string() +
                            " out=" + b.string() + " bin=" + e.bin.string();
  r = sh(snake);
  ASSERT_EQ(r.rc, 0) << r.out;
  for (const auto& c : kCases)
    for (const auto& s : stages()) {
      json ra = result_of(a / c / s.name), rb = result_of(b / c / s.name);
      bool stopped = c == "aorta_phantom" && s.name != "segmentation" && s.name != "particles";
      EXPECT_EQ(ra.is_null(), stopped) << c << "/" << s.name;
      EXPECT_EQ(fs::exists(b / c / s.name), !stopped) << c << "/" << s.name;
      EXPECT_EQ(ra, rb) << c << "/" << s.name;
    }
  EXPECT_EQ(read_text(a / "cohort/cohort_long.csv"), read_text(b / "cohort/cohort_long.csv"));
  EXPECT_NE(read_text(b / "cohort/cohort_long.csv").find("mitral_phantom_small,"),
            std::string::npos);
  // Snakemake's folders satisfy the stages' skip rule: a batch over them reruns nothing.
  r = e.batch(b);
  EXPECT_NE(r.out.find("3 cases: 0 done, 3 skipped, 0 failed"), std::string::npos) << r.out;
  // Snakemake itself has nothing left to do, and the Slurm profile parses (dry run).
  r = sh(snake + " -n");
  EXPECT_NE(r.out.find("Nothing to be done"), std::string::npos) << r.out;
  r = sh(snake + " -n --forceall --profile " +
         q(fs::path(VALVESPH_SOURCE_DIR) / "pipelines/profiles/slurm"));
  EXPECT_EQ(r.rc, 0) << r.out;
}

TEST(PipelineCohortEngines, SnakemakeRefusesACaseIdThatIsTheDriversOwnFolder) {
  if (sh("snakemake --version").rc != 0)
    GTEST_SKIP() << "snakemake is not installed (scripts/install_deps.sh installs it)";
  Engines e("it_snake_reserved");
  fs::path c = e.ex / "cohort/mitral_phantom_small.json";
  edit_json(c, [](json& j) { j["id"] = "cohort"; });
  Shell r = sh("cd " + q(e.dir) + " && snakemake -n -s " +
               q(fs::path(VALVESPH_SOURCE_DIR) / "pipelines/Snakefile") +
               " --cores 1 --config cohort=" + e.csv.string() + " out=" + (e.dir / "out").string() +
               " bin=" + e.bin.string());
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.out.find(c.string() + ": id: 'cohort' is reserved (OUT/cohort/ holds the cohort "
                                    "tables); choose another case id"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(e.dir / "out"));
}

TEST(PipelineCohortEngines, SlurmArrayTaskRunsItsRow) {
  Engines e("it_slurm");
  fs::path out = e.dir / "out";
  fs::path script = fs::path(VALVESPH_SOURCE_DIR) / "pipelines/slurm/valvesph_array.sbatch";
  Shell r = sh("SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=1 VALVESPH_BIN=" + q(e.bin) + " bash " +
               q(script) + " " + q(e.csv) + " " + q(out));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::exists(out / "mitral_phantom_small/report/manifest.json"));
  EXPECT_FALSE(fs::exists(out / "mitral_phantom"));
  EXPECT_FALSE(fs::exists(out / "aorta_phantom"));
  r = sh("VALVESPH_BIN=" + q(e.bin) + " bash " + q(script) + " " + q(e.csv) + " " + q(out));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos) << r.out;
}
