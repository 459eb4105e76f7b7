// The per-patient report: one self-contained HTML page (styles, SVG plots and PNG pictures
// inline) from a case's stage folders, plus the figures as separate files.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "valvesph/reports/case_data.hpp"

namespace vsph::reports {

struct ReportOptions {
  std::string mr_etiology = "primary";  // mitral EROA grading: primary or secondary MR
  bool pictures = true;                 // render VTK pictures
  int picture_width = 800, picture_height = 600;
  int render_timeout_s = 120;
  fs::path renderer;                    // valvesph-render
  fs::path work_dir;                    // scratch for the renderer's files
  json report_config = json::object();  // this stage's resolved config (shown in provenance)
  std::string tool_version, git_commit;
};

struct ReportOutput {
  std::string html;
  std::map<std::string, std::string> figures;  // file name -> content (SVG text, PNG bytes)
  json summary = json::object();               // counts for the manifest
};

/// Builds the report of `main`; `compared` are other scenarios of the same patient.
ReportOutput build_report(const CaseData& main, const std::vector<CaseData>& compared,
                          const ReportOptions& opt);

}  // namespace vsph::reports
