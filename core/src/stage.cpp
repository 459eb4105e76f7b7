#include "valvesph/core/stage.hpp"

#include <fcntl.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/interrupt.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/version.hpp"

namespace vsph {

const Config& StageContext::section(const std::string& name) const {
  auto it = sections.find(name);
  VSPH_CHECK(it != sections.end(), "stage does not own case section '" << name << "'");
  return it->second;
}

void StageContext::mark_checkpoint_dir(const fs::path& dir) const {
  write_file_atomic(dir / "identity.json", identity.to_json().dump(2) + "\n");
}

std::string StageContext::resume_mismatch(const fs::path& manifest_file) const {
  if (!fs::is_regular_file(manifest_file)) return manifest_file.filename().string() + " is missing";
  Manifest then;
  try {
    then = Manifest::from_json(read_json_file(manifest_file.string()), manifest_file.string());
  } catch (const Error& e) {
    return std::string("unreadable (") + e.what() + ")";
  }
  json was = then.config, is = identity.config;
  for (const std::string& key : resume_ignores) {
    const json::json_pointer p(key);
    for (json* j : {&was, &is})
      if (j->contains(p)) j->at(p.parent_pointer()).erase(p.back());
  }
  then.config_hash = config_hash(was);
  return identity_mismatch(then, identity.tool_version, is, identity.inputs);
}

json resolved_config(const Case& c, const std::map<std::string, Config>& sections) {
  json j{{"id", c.id}, {"scenario", c.scenario}};
  for (const auto& [name, cfg] : sections) j[name] = cfg.values();
  return j;
}

namespace {

std::string help_text(const StageSpec& spec) {
  std::string s = spec.purpose + "\n\nCase-file parameters:\n";
  for (const auto& [name, schema] : spec.sections) s += schema->help(name + ".");
  return s;
}

// The outputs of an earlier stage this one reads, keyed relative to this stage's folder. Its
// log is not one: a rerun that changed no result changes only the log's timestamps.
std::vector<InputFile> previous_outputs(const fs::path& dir, const fs::path& stage_dir) {
  auto m = Manifest::read(dir);
  VSPH_CHECK(m, dir.string() << ": no manifest.json (run the stage that writes it first)");
  VSPH_CHECK(m->status == "ok", dir.string() << ": stage " << m->stage << " did not finish");
  std::vector<InputFile> files;
  for (const auto& [rel, sha] : m->outputs) {
    if (rel == "log.txt") continue;
    files.push_back({input_key(dir / rel, stage_dir, {}, true), dir / rel});
  }
  return files;
}

// A stage replaces its --out folder: refuse one that is not this stage's (another stage's
// output, or a folder of the user's that holds no manifest at all).
void check_out_folder(const fs::path& dir, const std::string& stage) {
  std::error_code ec;
  if (!fs::is_directory(dir) || fs::is_empty(dir, ec)) return;
  VSPH_CHECK(fs::is_regular_file(dir / "manifest.json"),
             dir.string() << ": --out is not empty and holds no manifest.json of a valvesph stage; "
                             "refusing to replace it (give a new or empty folder)");
  std::optional<Manifest> m;
  try {
    m = Manifest::read(dir);
  } catch (const Error&) {
    return;  // a damaged manifest of a stage folder: the stage rewrites it
  }
  VSPH_CHECK(m->stage == stage, dir.string() << ": --out holds the output of stage " << m->stage
                                             << " (manifest.json), not " << stage
                                             << "; refusing to replace it");
}

// The scratch folder (checkpoints) a run may continue: none without --resume or with --force;
// one made with another tool version, configuration or inputs is discarded with a warning.
void prepare_scratch(const StageContext& ctx, bool force) {
  std::error_code ec;
  if (!fs::exists(ctx.scratch)) return;
  std::string why;
  if (force && ctx.resume) {
    why = "--force";
  } else if (!ctx.resume) {
    why = "no --resume";
  } else {
    why = ctx.resume_mismatch(ctx.scratch / "identity.json");
    if (!why.empty()) why = "it was made with another run: " + why;
  }
  if (why.empty()) return;
  if (ctx.resume)
    log::warn() << ctx.scratch.string() << ": checkpoint discarded (" << why
                << "); the run starts from the beginning";
  fs::remove_all(ctx.scratch, ec);
  VSPH_CHECK(!ec, ctx.scratch.string()
                      << ": cannot remove the old checkpoint (" << ec.message() << ")");
}

// Descriptors a stage inherits (the driver's case lock) stay with the stage but are not passed
// on to the programs it starts (xvfb-run, a browser): those may outlive it and hold the case.
void keep_inherited_descriptors() {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc/self/fd", ec)) {
    int fd = -1;
    try {
      fd = std::stoi(e.path().filename().string());
    } catch (const std::exception&) {
      continue;
    }
    if (fd > 2) ::fcntl(fd, F_SETFD, ::fcntl(fd, F_GETFD) | FD_CLOEXEC);
  }
}

// The case's scenario must be one the stage runs.
void check_scenario(const StageSpec& spec, const Case& c) {
  if (std::find(spec.scenarios.begin(), spec.scenarios.end(), c.scenario) != spec.scenarios.end())
    return;
  std::string names;
  for (const std::string& s : spec.scenarios) names += (names.empty() ? "" : ", ") + s;
  VSPH_FAIL(c.file.string() << ": scenario: '" << c.scenario << "' is not one of " << names << " ("
                            << spec.tool << ")");
}

int run(const StageSpec& spec, const std::string& case_file, const std::vector<std::string>& ins,
        const std::string& out, bool force, int threads, bool resume, bool check_only) {
  auto t0 = std::chrono::steady_clock::now();
  Case c = load_case(case_file);
  check_scenario(spec, c);
  std::map<std::string, Config> sections;
  for (const auto& [name, schema] : spec.sections) sections.emplace(name, c.config(name, *schema));
  if (check_only) {
    std::cout << spec.tool << ": " << c.file.string() << ": configuration is valid\n";
    return 0;
  }
  VSPH_CHECK(
      static_cast<int>(ins.size()) >= spec.min_in && static_cast<int>(ins.size()) <= spec.max_in,
      "--in: " << spec.tool << " takes " << spec.min_in
               << (spec.min_in == spec.max_in ? "" : " to " + std::to_string(spec.max_in))
               << " input folders, got " << ins.size());
  fs::path final_out = fs::absolute(out).lexically_normal();
  VSPH_CHECK(!fs::exists(final_out) || fs::is_directory(final_out),
             final_out.string() << ": --out exists and is not a folder");
  check_out_folder(final_out, spec.stage);
  std::vector<fs::path> in_dirs;
  std::vector<InputFile> input_files;
  for (const auto& d : ins) {
    fs::path p = fs::absolute(d).lexically_normal();
    VSPH_CHECK(fs::is_directory(p), p.string() << ": --in folder does not exist");
    in_dirs.push_back(p);
    for (auto& f : previous_outputs(p, final_out)) input_files.push_back(f);
  }
  if (spec.case_inputs)
    for (auto& f : spec.case_inputs(c, sections))
      input_files.push_back({input_key(f, final_out, c.file, false), f});
  for (const auto& f : input_files)
    VSPH_CHECK(fs::is_regular_file(f.path), f.path.string() << ": input file does not exist");

  json config = resolved_config(c, sections);
  auto inputs = hash_inputs(input_files);
  if (!force) {
    SkipDecision d = decide_skip(final_out, tool_version(), config, inputs);
    if (d.skip) {
      std::cout << spec.tool << ": " << final_out.string() << " is up to date, skipped\n";
      return 0;
    }
    log::info() << spec.tool << ": running (" << d.reason << ")";
  }

#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
  int used_threads = omp_get_max_threads();
#else
  int used_threads = 1;
#endif

  Manifest m;
  m.stage = spec.stage;
  m.tool_version = tool_version();
  m.git_commit = git_commit();
  m.inputs = inputs;
  m.config = config;
  m.config_hash = config_hash(config);
  m.start = now_iso8601();

  StagingDir staging(final_out);
  fs::path scratch = final_out;
  scratch += ".scratch";  // created by a stage that needs it (checkpoints)
  log::set_file(staging.dir() / "log.txt");
  StageContext ctx{c, sections, in_dirs, staging.dir(), final_out, scratch, used_threads, resume};
  ctx.identity = m;
  ctx.identity.status = "checkpoint";
  ctx.resume_ignores = spec.resume_ignores;
  prepare_scratch(ctx, force);
  spec.run(ctx);
  log::set_file({});

  m.end = now_iso8601();
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.status = "ok";
  m.summary = ctx.summary;
  m.summary["threads"] = used_threads;
  m.outputs = hash_outputs(staging.dir());
  m.write(staging.dir());
  staging.commit();
  std::error_code ec;
  fs::remove_all(scratch, ec);
  std::cout << spec.tool << ": done in " << m.wall_s << " s -> " << final_out.string() << "\n";
  return 0;
}

}  // namespace

int run_stage(int argc, char** argv, const StageSpec& spec) {
  keep_inherited_descriptors();
  CLI::App app(spec.purpose, spec.tool);
  app.footer(help_text(spec));
  std::string case_file, out, level = "info";
  std::vector<std::string> ins;
  bool force = false, resume = false, check_only = false;
  int threads = 0;
  app.add_option("--case", case_file, "case file (JSON)")->required();
  if (spec.max_in > 0) app.add_option("--in", ins, "earlier stage folder(s)");
  app.add_option("--out", out, "this stage's output folder");
  app.add_flag("--force", force, "run even if the manifest says up to date");
  app.add_option("--threads", threads, "OpenMP threads (0: all cores)")->check(CLI::Range(0, 4096));
  app.add_option("--log-level", level, "error, warn, info or debug");
  app.add_flag("--check", check_only, "validate the case file and exit");
  if (spec.supports_resume)
    app.add_flag("--resume", resume, "continue from the last checkpoint in the output folder");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << spec.tool << ": error: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    log::set_level(log::parse_level(level));
    if (!check_only) VSPH_CHECK(!out.empty(), "--out is required");
    return run(spec, case_file, ins, out, force, threads, resume, check_only);
  } catch (const Interrupted& e) {
    log::set_file({});
    std::cerr << spec.tool << ": " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const std::exception& e) {
    log::set_file({});
    std::cerr << spec.tool << ": error: " << error_text(e) << "\n";
    return 1;
  }
}

}  // namespace vsph
