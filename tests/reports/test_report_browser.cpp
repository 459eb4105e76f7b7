// A real browser opens the report: headless Chromium (Debian package `chromium`, installed by
// scripts/install_deps.sh) loads report.html offline, every <img> decodes (checked by a small
// script in a copy of the page that writes a marker into the DOM), and a screenshot of the
// page is not blank (pixel variance, PNG read with VTK). report.pdf: pages, page one.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "fixture_tree.hpp"
#include "valvesph/core/process.hpp"

using namespace vsph::test;

namespace {

fs::path chromium() {
  for (const char* n : {"chromium", "chromium-browser"})
    if (auto p = vsph::find_in_path(n); !p.empty()) return p;
  return {};
}

std::string browser_cmd(const fs::path& exe, const fs::path& profile) {
  return exe.string() +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
         " --disable-background-networking --disable-component-update --disable-sync"
         " --user-data-dir=" +
         profile.string();
}

const char* kImageCheck =
    "<script>window.addEventListener('load',function(){var im=document.images,ok=0,bad=[];"
    "for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)ok++;"
    "else bad.push(im[i].alt);}var sv=document.querySelectorAll('figure svg'),sok=0;"
    "for(var j=0;j<sv.length;j++){var r=sv[j].getBoundingClientRect();if(r.width>0&&r.height>0)"
    "sok++;}var d=document.createElement('div');d.id='vsph-check';d.textContent='IMAGES '+ok+"
    "'/'+im.length+' SVG '+sok+'/'+sv.length+' FAILED['+bad.join('|')+']';"
    "document.body.appendChild(d);});</script>";

}  // namespace

TEST(ReportBrowser, ChromiumLoadsEveryImageAndTheScreenshotIsNotBlank) {
  fs::path exe = chromium();
  if (exe.empty())
    GTEST_SKIP() << "chromium not found in PATH: install the Debian package chromium "
                    "(scripts/install_deps.sh does) to run the browser test";
  fs::path out = fresh_dir("browser");
  fs::path c = make_case_tree(out, {"metrics_aortic.json", "curves_aortic.csv", true, true});
  fs::path cf = write_case_file(c, R"({"picture_width": 400, "picture_height": 300})");
  int rc = run(std::string(VALVESPH_BIN_DIR) + "/valvesph-report --case " + cf.string() + " --in " +
                   (c / "metrics").string() + " --in " + (c / "solver").string() + " --out " +
                   (c / "report").string(),
               out / "report_log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "report_log.txt");
  std::string html = read_text(c / "report" / "report.html");
  size_t expected_images = 0;
  for (size_t p = html.find("<img "); p != std::string::npos; p = html.find("<img ", p + 1))
    ++expected_images;
  bool can_render = std::getenv("DISPLAY") || !vsph::find_in_path("xvfb-run").empty();
  if (can_render) {
    EXPECT_GE(expected_images, 6u) << "pictures were not rendered";
  }

  // 1. Every image decodes, every SVG plot has a size (the check script runs after load).
  std::string checked = html;
  checked.insert(checked.rfind("</body>"), kImageCheck);
  std::ofstream(out / "check.html") << checked;
  rc = run(browser_cmd(exe, out / "profile1") + " --virtual-time-budget=5000 --dump-dom file://" +
               (out / "check.html").string(),
           out / "dom.txt");  // the DOM on stdout, Chromium's messages on stderr
  std::string dom = read_text(out / "dom.txt");
  ASSERT_EQ(rc, 0) << dom.substr(0, 2000);
  std::smatch m;
  std::string marker_re = "IMAGES (\\d+)/(\\d+) SVG (\\d+)/(\\d+) FAILED\\[([^\\]]*)\\]";
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(marker_re))) << "no check marker in the DOM";
  EXPECT_EQ(std::stoul(m[2]), expected_images);
  EXPECT_EQ(m[1], m[2]) << "images that did not load: " << m[5];
  EXPECT_GE(std::stoul(m[4]), 5u);
  EXPECT_EQ(m[3], m[4]);

  // 2. A screenshot of the page is not blank.
  fs::path shot = out / "shot.png";
  rc = run(browser_cmd(exe, out / "profile2") + " --window-size=1000,1600 --screenshot=" +
               shot.string() + " file://" + (c / "report" / "report.html").string(),
           out / "chromium2.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "chromium2.txt");
  ASSERT_TRUE(fs::exists(shot));
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(shot.c_str());
  reader->Update();
  vtkDataArray* px = reader->GetOutput()->GetPointData()->GetScalars();
  ASSERT_NE(px, nullptr);
  int nc = px->GetNumberOfComponents();
  double sum = 0, sum2 = 0;
  size_t dark = 0, n = static_cast<size_t>(px->GetNumberOfTuples());
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i) {
    double l = 0;
    for (int k = 0; k < std::min(nc, 3); ++k) l += px->GetComponent(i, k) / std::min(nc, 3);
    sum += l, sum2 += l * l;
    dark += l < 128;
  }
  double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  // Text, tables and plots on white: a blank page has sd 0 and no dark pixels.
  EXPECT_GT(sd, 10.0) << "screenshot looks blank (grey-level sd " << sd << ")";
  EXPECT_GT(static_cast<double>(dark) / n, 0.005) << "almost no dark pixels in the screenshot";
  remove_output(out);
}

// report.pdf is Chromium's print of the HTML: a PDF of several A4 pages whose first page holds
// the findings (read back with poppler's pdfinfo and pdftotext, Debian package poppler-utils).
TEST(ReportPdf, OpensWithTheFindingsOnPageOne) {
  if (chromium().empty())
    GTEST_SKIP() << "chromium not found in PATH: install the Debian package chromium "
                    "(scripts/install_deps.sh does) to run the browser test";
  ASSERT_FALSE(vsph::find_in_path("pdftotext").empty())
      << "pdftotext not found: install the Debian package poppler-utils (scripts/install_deps.sh)";
  fs::path out = fresh_dir("pdf");
  fs::path mdir = fs::path(VALVESPH_SOURCE_DIR) / "tests/metrics/fixtures";
  TreeOptions o{(mdir / "metrics_example.json").string(), (mdir / "curves_example.csv").string()};
  o.leaflet_fields = true;
  o.particles = true;
  fs::path c = make_case_tree(out, o);
  fs::path cf = write_case_file(c, R"({"pdf": true, "picture_width": 400, "picture_height": 300})");
  int rc = run(std::string(VALVESPH_BIN_DIR) + "/valvesph-report --case " + cf.string() + " --in " +
                   (c / "metrics").string() + " --in " + (c / "particles").string() + " --out " +
                   (c / "report").string(),
               out / "report_log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "report_log.txt");
  const fs::path pdf = c / "report" / "report.pdf";
  ASSERT_TRUE(fs::exists(pdf));
  EXPECT_EQ(read_text(pdf).substr(0, 5), "%PDF-");
  ASSERT_EQ(run("pdfinfo " + pdf.string(), out / "info.txt"), 0) << read_text(out / "info.txt");
  std::smatch m;
  const std::string info = read_text(out / "info.txt");
  ASSERT_TRUE(std::regex_search(info, m, std::regex("Pages:\\s+(\\d+)")));
  EXPECT_GE(std::stoi(m[1]), 3) << "not paginated";
  EXPECT_NE(info.find("(A4)"), std::string::npos) << "not A4: " << info;
  auto page = [&](int k) {
    fs::path t = out / ("page" + std::to_string(k) + ".txt");
    EXPECT_EQ(run("pdftotext -f " + std::to_string(k) + " -l " + std::to_string(k) + " " +
                      pdf.string() + " " + t.string(),
                  out / "pdftotext.txt"),
              0);
    // One space for each run of white space: table cells wrap their text.
    return std::regex_replace(read_text(t), std::regex("\\s+"), " ");
  };
  const std::string one = page(1), two = page(2);
  for (const char* s : {"Findings", "Mitral regurgitation", "EROA 10.2 mm^2", "none or mild",
                        "Coaptation length and height", "Valve closing and opening"})
    EXPECT_NE(one.find(s), std::string::npos) << "page one lacks " << s << ":\n" << one;
  EXPECT_EQ(one.find("computed metrics"), std::string::npos) << "details on page one";
  EXPECT_NE(two.find("computed metrics"), std::string::npos) << "details do not start page two";
  // The findings' picture is on page one (when pictures can be rendered here).
  if (std::getenv("DISPLAY") || !vsph::find_in_path("xvfb-run").empty()) {
    ASSERT_EQ(run("pdfimages -list " + pdf.string(), out / "images.txt"), 0);
    EXPECT_TRUE(
        std::regex_search(read_text(out / "images.txt"), std::regex("\\n\\s+1\\s+0\\s+image")))
        << read_text(out / "images.txt");
  }
  remove_output(out);
}

// Without Chromium the stage fails with one line naming report.pdf and leaves no report.
TEST(ReportPdf, WithoutChromiumOneLineErrorAndNoOutput) {
  fs::path out = fresh_dir("pdf_nochromium");
  fs::path c = make_case_tree(out, {"metrics_aortic.json", "curves_aortic.csv"});
  fs::path cf = write_case_file(c, R"({"pdf": true, "pictures": false})");
  int rc = run("env PATH=/nonexistent " + std::string(VALVESPH_BIN_DIR) +
                   "/valvesph-report --case " + cf.string() + " --in " + (c / "metrics").string() +
                   " --out " + (c / "report").string(),
               out / "log.txt");
  EXPECT_NE(rc, 0);
  const std::string log = read_text(out / "log.txt");
  EXPECT_NE(log.find("report.pdf: chromium not found in PATH"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(c / "report" / "report.html"));
  remove_output(out);
}
