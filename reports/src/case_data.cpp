#include "valvesph/reports/case_data.hpp"

#include <algorithm>

#include "valvesph/core/check.hpp"

namespace vsph::reports {

const std::vector<std::string>& report_input_stages() {
  static const std::vector<std::string> s{"segmentation", "particles", "solver", "metrics"};
  return s;
}

std::map<std::string, StageFolder> identify_stage_folders(const std::vector<fs::path>& dirs) {
  std::map<std::string, StageFolder> out;
  const auto& known = report_input_stages();
  for (const auto& d : dirs) {
    auto m = Manifest::read(d);
    VSPH_CHECK(m, d.string() << ": no manifest.json");
    VSPH_CHECK(m->status == "ok", d.string() << ": stage " << m->stage << " did not finish");
    VSPH_CHECK(std::find(known.begin(), known.end(), m->stage) != known.end(),
               d.string() << "/manifest.json: stage '" << m->stage
                          << "' is not one the report reads (segmentation, particles, solver, "
                             "metrics)");
    VSPH_CHECK(!out.count(m->stage), d.string() << ": a second " << m->stage << " folder (first: "
                                                << out[m->stage].dir.string() << ")");
    out[m->stage] = {d, *m};
  }
  VSPH_CHECK(out.count("metrics"), "--in: none of the folders is a metrics stage folder");
  return out;
}

std::map<std::string, StageFolder> case_output_folders(const fs::path& case_dir) {
  VSPH_CHECK(fs::is_directory(case_dir), case_dir.string() << ": folder does not exist");
  std::vector<fs::path> dirs;
  // A metrics folder itself, or a case output folder holding stage folders.
  if (fs::exists(case_dir / "manifest.json")) {
    dirs.push_back(case_dir);
  } else {
    for (const auto& s : report_input_stages())
      if (fs::exists(case_dir / s / "manifest.json")) dirs.push_back(case_dir / s);
  }
  VSPH_CHECK(!dirs.empty(), case_dir.string() << ": neither a metrics folder nor a case output "
                                                 "folder with stage folders");
  return identify_stage_folders(dirs);
}

const StageFolder* CaseData::stage(const std::string& name) const {
  auto it = folders.find(name);
  return it == folders.end() ? nullptr : &it->second;
}

CaseData load_case_data(std::map<std::string, StageFolder> folders) {
  CaseData c;
  c.folders = std::move(folders);
  const StageFolder& m = c.folders.at("metrics");
  fs::path mj = m.dir / "metrics.json";
  VSPH_CHECK(fs::exists(mj), mj.string() << ": the metrics folder has no metrics.json");
  c.metrics = read_metrics_file(mj);
  if (m.manifest.outputs.count("curves.csv")) {
    c.curves = read_curves_file(m.dir / "curves.csv");
  } else {
    c.curves_note = "the metrics stage wrote no curves.csv";
  }
  return c;
}

std::vector<fs::path> compared_case_files(const fs::path& case_dir) {
  auto folders = case_output_folders(case_dir);
  const StageFolder& m = folders.at("metrics");
  std::vector<fs::path> files{m.dir / "manifest.json", m.dir / "metrics.json"};
  if (m.manifest.outputs.count("curves.csv")) files.push_back(m.dir / "curves.csv");
  return files;
}

}  // namespace vsph::reports
