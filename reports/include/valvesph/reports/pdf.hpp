// report.pdf: the report's HTML printed by headless Chromium (Debian package chromium), A4,
// paginated by the page's print styles (findings alone on page one).
#pragma once
#include <filesystem>

namespace vsph::reports {

namespace fs = std::filesystem;

/// Chromium in PATH (chromium, then chromium-browser); empty when there is none.
fs::path find_chromium();

/// Prints `html` to `pdf` (written whole or not at all); `work_dir` holds Chromium's profile
/// and log. Throws with one line naming the file when Chromium is absent, fails, runs past
/// `timeout_s` or writes no PDF.
void print_pdf(const fs::path& html, const fs::path& pdf, const fs::path& work_dir, int timeout_s);

}  // namespace vsph::reports
