#include "valvesph/pipelines/run_case.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/case.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/process.hpp"
#include "valvesph/pipelines/case_lock.hpp"
#include "valvesph/pipelines/out_layout.hpp"
#include "valvesph/pipelines/record.hpp"
#include "valvesph/pipelines/stages.hpp"

namespace vsph::pipe {

bool CaseOutcome::any_ran() const {
  for (const auto& s : stages)
    if (s.outcome == "ran") return true;
  return false;
}

std::vector<std::string> CaseOutcome::errors() const {
  std::vector<std::string> v;
  for (const std::string* e : {&error, &record_error})
    if (!e->empty()) v.push_back(*e);
  return v;
}

bool CaseOutcome::all_available() const {
  for (const auto& s : stages)
    if (s.outcome == "not_available") return false;
  return true;
}

void require_stages(const fs::path& bin_dir, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i <= to; ++i) {
    const StageInfo& s = stages()[i];
    VSPH_CHECK(!stage_executable(bin_dir, s).empty(),
               (bin_dir / s.tool).string()
                   << ": stage executable not found (stage " << s.name << " is not built"
                   << (i > 0 ? "; --to " + stages()[i - 1].name + " runs the stages before it"
                             : std::string())
                   << ")");
  }
}

void prepare_out_root(const fs::path& out_root) {
  std::error_code ec;
  VSPH_CHECK(!fs::exists(out_root) || fs::is_directory(out_root),
             out_root.string() << ": output folder exists and is not a folder");
  fs::create_directories(out_root, ec);
  VSPH_CHECK(!ec, out_root.string()
                      << ": cannot create the output folder (" << ec.message() << ")");
  VSPH_CHECK(
      ::access(out_root.c_str(), W_OK | X_OK) == 0,
      out_root.string() << ": output folder is not writable (" << std::strerror(errno) << ")");
}

int threads_per_job(int total, int jobs) {
  if (total <= 0) total = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, total / std::max(1, jobs));
}

namespace {

// A stage killed mid-run (kill -9) leaves its staging folder "<stage>.partial-<pid>-<n>";
// remove those whose process is gone. The scratch folder (checkpoints) is kept for --resume.
void remove_dead_staging(const fs::path& case_dir, const std::string& stage) {
  std::error_code ec;
  const std::string prefix = stage + ".partial-";
  for (const auto& e : fs::directory_iterator(case_dir, ec)) {
    std::string n = e.path().filename().string();
    if (!n.starts_with(prefix)) continue;
    long pid = std::atol(n.c_str() + prefix.size());
    if (pid > 0 && !process_alive(static_cast<pid_t>(pid))) fs::remove_all(e.path(), ec);
  }
}

bool finished(const fs::path& stage_dir) {
  try {
    auto m = Manifest::read(stage_dir);
    return m && m->status == "ok";
  } catch (const Error&) {
    return false;
  }
}

// The case's own `pipeline` section: a case may declare the last stage it runs (for example
// while a later stage cannot yet handle its inputs), with the reason shown to the user.
std::shared_ptr<Schema> pipeline_schema() {
  std::vector<std::string> names;
  for (const auto& s : stages()) names.push_back(s.name);
  auto sc = Schema::make("pipeline");
  sc->string("last_stage", names.back(), "last stage this case runs; later ones are not run", names)
      .string("reason", "", "why the case stops early (shown by the driver)");
  return sc;
}

std::string seconds(double s) {
  std::ostringstream os;
  os.precision(s < 10 ? 2 : 3);
  os << s << " s";
  return os.str();
}

// Writes pipeline.json; a failure (a full disk) is returned as a line, never thrown, so that it
// is shown beside the stage's own error and not instead of it.
std::string try_write(const CaseRecord& rec, const fs::path& case_dir) {
  try {
    rec.write(case_dir);
    return {};
  } catch (const std::exception& e) {
    return std::string("pipeline record not updated: ") + e.what();
  }
}

// `--check` of every built stage from segmentation to `last`, whatever --from/--to select: a
// bad section anywhere makes the case file bad, and finding it costs one process start per
// stage instead of the stages before it. Returns the first rejecting stage and its error line.
std::optional<std::pair<std::size_t, std::string>> check_sections(const fs::path& case_file,
                                                                  const fs::path& case_dir,
                                                                  std::size_t last,
                                                                  const RunOptions& opt) {
  for (std::size_t i = 0; i <= last; ++i) {
    fs::path exe = stage_executable(opt.bin_dir, stages()[i]);
    if (exe.empty()) continue;
    ProcessResult r = run_process({exe.string(), "--case", case_file.string(), "--check"},
                                  case_dir / "logs" / "check.log");
    if (!r.ok()) return std::pair{i, r.error};
  }
  return std::nullopt;
}

// The stage's command line: the case, its earlier stages' folders, its own folder.
std::vector<std::string> stage_argv(const fs::path& exe, const StageInfo& s,
                                    const fs::path& case_file, const fs::path& case_dir,
                                    const RunOptions& opt) {
  std::vector<std::string> argv{exe.string(), "--case", case_file.string()};
  for (const auto& in : s.inputs) {
    argv.push_back("--in");
    argv.push_back((case_dir / in).string());
  }
  argv.push_back("--out");
  argv.push_back((case_dir / s.name).string());
  if (opt.force) argv.push_back("--force");
  if (opt.threads > 0) {
    argv.push_back("--threads");
    argv.push_back(std::to_string(opt.threads));
  }
  return argv;
}

}  // namespace

CaseOutcome run_case(const fs::path& case_file, const fs::path& out_root, const RunOptions& opt,
                     const Reporter& report) {
  CaseOutcome out;
  out.case_file = fs::absolute(case_file).lexically_normal();
  Case c;
  try {
    c = load_case(out.case_file);
    check_case_id(c.id, out.case_file);
  } catch (const Error& e) {
    out.error = e.what();
    report(out.case_file.string() + ": FAILED: " + out.error);
    return out;
  }
  out.case_id = c.id;
  out.case_dir = fs::absolute(out_root).lexically_normal() / c.id;
  const std::string tag = c.id + ": ";
  auto fail = [&](const std::string& error) {
    out.error = error;
    report(tag + "FAILED: " + out.error);
    return out;
  };
  CaseRecord rec;
  std::optional<CaseLock> lock;
  try {
    fs::create_directories(out.case_dir);
    lock.emplace(out.case_dir);
    fs::create_directories(out.case_dir / "logs");
    rec = CaseRecord::read(out.case_dir).value_or(CaseRecord{});
  } catch (const Error& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(out.case_dir.string() + ": " + e.what());
  }
  rec.case_id = c.id;
  rec.case_file = out.case_file;
  auto save = [&] {
    out.record_error = try_write(rec, out.case_dir);
    if (!out.record_error.empty()) report(tag + "FAILED: " + out.record_error);
  };
  const json content = case_content(c.raw);
  std::size_t case_last = stages().size() - 1;  // the case's own pipeline.last_stage
  std::string stop_note;
  try {
    Config pc = c.config("pipeline", *pipeline_schema());
    case_last = stage_index(pc.string("last_stage"));
    stop_note = "the case stops after " + stages()[case_last].name +
                (pc.string("reason").empty() ? "" : ": " + pc.string("reason"));
  } catch (const Error& e) {
    return fail(e.what());
  }
  const std::size_t last = std::min(opt.to, case_last);

  if (auto bad = check_sections(out.case_file, out.case_dir, case_last, opt)) {
    const StageInfo& s = stages()[bad->first];
    StageRecord& sr = rec.stages[s.name];
    sr.outcome = "failed";
    sr.error = bad->second;
    sr.time = now_iso8601();
    sr.log = "logs/check.log";
    for (std::size_t i = opt.from; i <= opt.to; ++i)
      out.stages.push_back({stages()[i].name, i == bad->first ? "failed" : "not_run", {}});
    report(tag + s.name + ": FAILED: " + bad->second + " (checked before any stage runs)");
    out.error = s.name + ": " + bad->second;
    save();
    return out;
  }

  for (std::size_t i = 0; i < opt.from; ++i) {
    const StageInfo& s = stages()[i];
    if (!finished(out.case_dir / s.name))
      return fail((out.case_dir / s.name).string() + ": stage " + s.name +
                  " has not finished; run it first (without --from/--only " +
                  stages()[opt.from].name + ")");
  }

  for (std::size_t i = opt.from; i <= opt.to; ++i) {
    const StageInfo& s = stages()[i];
    if (i > last) {
      report(tag + s.name + ": not run (" + stop_note + ")");
      out.stages.push_back({s.name, "not_requested"});
      continue;
    }
    StageOutcome so;
    so.stage = s.name;
    if (out.failed()) {
      so.outcome = "not_run";
      out.stages.push_back(so);
      continue;
    }
    fs::path exe = stage_executable(opt.bin_dir, s);
    StageRecord& sr = rec.stages[s.name];
    sr.time = now_iso8601();
    if (exe.empty()) {
      so.outcome = "not_available";
      so.error = (opt.bin_dir / s.tool).string() + " is not built";
      sr.outcome = so.outcome;
      sr.error = so.error;
      out.stages.push_back(so);
      if (!opt.stop_at_unavailable) {
        out.error = so.error;
        report(tag + s.name + ": FAILED: " + so.error);
      } else {
        report(tag + s.name + ": not available (" + so.error + "); the chain stops here");
      }
      save();
      break;
    }
    fs::path scratch = out.case_dir / s.name;
    scratch += ".scratch";
    remove_dead_staging(out.case_dir, s.name);
    std::vector<std::string> argv = stage_argv(exe, s, out.case_file, out.case_dir, opt);
    std::error_code ec;
    const bool resume = s.resumable && fs::is_directory(scratch) && !fs::is_empty(scratch, ec);
    if (resume) {
      argv.push_back("--resume");
      report(tag + s.name + ": resuming from the checkpoint in " + scratch.string());
    }
    so.log = out.case_dir / "logs" / (s.name + ".log");
    ProcessResult r = run_process(argv, so.log, {.echo = opt.echo, .keep_fd = lock->fd()});
    so.wall_s = r.wall_s;
    sr.wall_s = r.wall_s;
    sr.log = fs::relative(so.log, out.case_dir).string();
    sr.time = now_iso8601();
    if (r.ok()) {
      so.outcome = r.skipped ? "skipped" : "ran";
      sr.outcome = so.outcome;
      sr.error.clear();
      sr.case_file = content;
      report(tag + s.name +
             (r.skipped ? ": up to date, skipped" : ": ran in " + seconds(r.wall_s)));
    } else {
      so.outcome = "failed";
      so.error = r.error;
      sr.outcome = so.outcome;
      sr.error = r.error;
      out.error = s.name + ": " + r.error;
      report(tag + s.name + ": FAILED: " + r.error + " (log: " + so.log.string() + ")");
    }
    out.stages.push_back(so);
    save();
  }
  return out;
}

}  // namespace vsph::pipe
