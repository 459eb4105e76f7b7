#include "valvesph/pipelines/batch.hpp"

#include <atomic>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <thread>

#include "valvesph/core/check.hpp"
#include "valvesph/core/interrupt.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/process.hpp"
#include "valvesph/pipelines/out_layout.hpp"
#include "valvesph/pipelines/stages.hpp"

namespace vsph::pipe {

BatchResult run_batch(const fs::path& csv, const fs::path& out_root, const BatchOptions& opt,
                      const Reporter& report) {
  std::vector<CohortEntry> entries = read_cohort(csv);
  if (opt.row > 0) {
    VSPH_CHECK(opt.row <= static_cast<int>(entries.size()),
               csv.string() << ": row " << opt.row << " requested, the cohort has "
                            << entries.size() << " cases");
    entries = {entries[opt.row - 1]};
  }
  VSPH_CHECK(opt.jobs >= 1, "--jobs: " << opt.jobs << " must be at least 1");
  prepare_out_root(out_root);
  require_stages(opt.run.bin_dir, opt.run.from, opt.run.to);

  const int jobs = std::min<int>(opt.jobs, static_cast<int>(entries.size()));
  RunOptions ro = opt.run;
  ro.threads = threads_per_job(opt.total_threads, jobs);
  ro.echo = {};
  std::mutex mu;
  Reporter locked = [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(mu);
    report(line);
  };
  BatchResult res;
  res.cases.resize(entries.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    // No case starts after a stop was asked for (the driver's StopRequest).
    for (std::size_t i; !stop_signal() && (i = next++) < entries.size();) {
      try {
        res.cases[i] = run_case(entries[i].case_file, out_root, ro, locked);
      } catch (const std::exception& e) {
        res.cases[i].case_file = entries[i].case_file;
        res.cases[i].case_id = entries[i].case_id;
        res.cases[i].error = e.what();
        locked(entries[i].case_file.string() + ": FAILED: " + e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (const auto& c : res.cases) {
    if (c.failed())
      ++res.failed;
    else if (c.any_ran())
      ++res.done;
    else
      ++res.skipped;
  }
  if (opt.cohort_tables && opt.run.to < stages().size() - 1)
    res.cohort = {"not made: the cohort tables need finished reports and this batch stopped at " +
                  stages()[opt.run.to].name + " (run it to report, then `valvesph cohort`)"};
  else if (opt.cohort_tables) {
    try {
      res.cohort = cohort_tables(opt.run.bin_dir, out_root, res.cases, report);
    } catch (const std::exception& e) {  // the cases' summary is printed all the same
      res.cohort = {std::string("FAILED: ") + e.what(), false};
    }
  }
  return res;
}

std::string format_summary(const BatchResult& r) {
  std::ostringstream os;
  os << r.cases.size() << (r.cases.size() == 1 ? " case: " : " cases: ") << r.done << " done, "
     << r.skipped << " skipped, " << r.failed << " failed\n";
  for (const auto& c : r.cases) {
    std::string name = c.case_id.empty() ? c.case_file.string() : c.case_id;
    if (c.failed()) {
      const auto errors = c.errors();
      os << "  failed   " << name << ": " << errors[0] << "\n";
      for (std::size_t i = 1; i < errors.size(); ++i) os << "           " << errors[i] << "\n";
      continue;
    }
    std::string ran;
    for (const auto& s : c.stages)
      if (s.outcome == "ran") ran += (ran.empty() ? "" : ", ") + s.stage;
    os << (ran.empty() ? "  skipped  " : "  done     ") << name << ": "
       << (ran.empty() ? "up to date" : "ran " + ran);
    for (const auto& s : c.stages)
      if (s.outcome == "not_available") os << "; " << s.stage << " and after not available";
    os << "\n";
  }
  if (!r.cohort.what.empty()) os << "cohort tables: " << r.cohort.what << "\n";
  return os.str();
}

CohortTables cohort_tables(const fs::path& bin_dir, const fs::path& out_root,
                           const std::vector<CaseOutcome>& cases, const Reporter& report) {
  const StageInfo& rep = stages().back();
  fs::path exe = stage_executable(bin_dir, rep);
  if (exe.empty()) return {"not made (" + rep.tool + " is not built)"};
  fs::path root = fs::absolute(out_root).lexically_normal();
  fs::create_directories(root / kLogsFolder);
  fs::path help_log = root / kLogsFolder / "report-help.txt";
  ProcessResult help = run_process({exe.string(), "--help"}, help_log);
  std::string text;
  {
    std::ifstream in(help_log);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  fs::remove(help_log);
  if (!help.ok() || text.find("--cohort") == std::string::npos)
    return {"not made (" + rep.tool + " offers no --cohort mode)"};
  int n = 0;
  std::string unreadable;  // cases whose report manifest cannot be read: reported, left out
  for (const auto& c : cases) {
    if (c.case_dir.empty()) continue;
    try {
      auto m = Manifest::read(c.case_dir / rep.name);
      if (m && m->status == "ok") ++n;
    } catch (const Error& e) {
      report(c.case_id + ": cohort: " + e.what());
      unreadable += (unreadable.empty() ? "" : ", ") + c.case_id;
    }
  }
  if (!unreadable.empty()) unreadable = "; report manifest unreadable: " + unreadable;
  const bool complete = unreadable.empty();
  if (n == 0) return {"not made (no case has a finished report" + unreadable + ")", complete};
  // valvesph-report --cohort OUT --out OUT/cohort: every case folder under OUT.
  fs::path out = root / kCohortFolder;
  std::vector<std::string> argv{exe.string(), "--cohort", root.string(), "--out", out.string()};
  const fs::path log = root / kLogsFolder / "cohort.log";
  ProcessResult r = run_process(argv, log);
  if (!r.ok()) {
    report("cohort: FAILED: " + r.error);
    return {"FAILED: " + r.error + " (log: " + log.string() + ")", false};
  }
  return {out.string() + "/ (" + std::to_string(n) + " of this cohort's cases have a report" +
              unreadable + ")",
          complete};
}

}  // namespace vsph::pipe
