#include "valvesph/reports/pdf.hpp"

#include <fstream>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/process.hpp"

namespace vsph::reports {

fs::path find_chromium() {
  for (const char* n : {"chromium", "chromium-browser"})
    if (auto p = find_in_path(n); !p.empty()) return p;
  return {};
}

void print_pdf(const fs::path& html, const fs::path& pdf, const fs::path& work_dir, int timeout_s) {
  const fs::path exe = find_chromium();
  VSPH_CHECK(!exe.empty(), pdf.string() << ": chromium not found in PATH: install the Debian "
                                           "package chromium (scripts/install_deps.sh does) or "
                                           "set report.pdf to false");
  fs::create_directories(work_dir);
  AtomicPath tmp(pdf);
  const fs::path log = work_dir / "chromium_log.txt";
  std::vector<std::string> argv{exe.string(),
                                "--headless",
                                "--no-sandbox",
                                "--disable-gpu",
                                "--no-first-run",
                                "--disable-background-networking",
                                "--disable-component-update",
                                "--disable-sync",
                                "--user-data-dir=" + (work_dir / "chromium_profile").string(),
                                "--no-pdf-header-footer",
                                "--print-to-pdf=" + tmp.tmp().string(),
                                "file://" + fs::absolute(html).string()};
  ProcessResult r = run_process(argv, log, {.timeout_s = timeout_s});
  VSPH_CHECK(!r.timed_out, pdf.string() << ": chromium ran past " << timeout_s << " s");
  VSPH_CHECK(r.exit_code == 0,
             pdf.string() << ": chromium failed (exit " << r.exit_code << "): " << r.error);
  std::ifstream in(tmp.tmp(), std::ios::binary);
  char head[5] = {};
  in.read(head, 5);
  VSPH_CHECK(in.gcount() == 5 && std::string(head, 5) == "%PDF-",
             pdf.string() << ": chromium wrote no PDF (see " << log.string() << ")");
  tmp.commit();
}

}  // namespace vsph::reports
