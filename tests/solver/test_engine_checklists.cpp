// solver/ENGINE.md's checklists name files that exist, the fluid-term checklist names at most 4
// outside tests/ (issue 25) and says how many, and every pair-term header is used by the loop.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = VALVESPH_SOURCE_DIR;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in) << "cannot read " << p;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Checklist {
  std::string name, text;
};

// The items "- **Name**: ..." of the section "## Checklists", each with its indented lines.
std::vector<Checklist> checklists(const std::string& md) {
  std::vector<Checklist> out;
  const size_t a = md.find("\n## Checklists");
  if (a == std::string::npos) return out;
  const size_t b = md.find("\n## ", a + 1);
  std::istringstream in(md.substr(a, b == std::string::npos ? std::string::npos : b - a));
  const std::regex head(R"(^- \*\*(.+?)\*\*(.*)$)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, head))
      out.push_back({m[1], m[2]});
    else if (!out.empty() && line.rfind("  ", 0) == 0)
      out.back().text += " " + line;
    else if (!out.empty())
      break;  // the end of the list
  }
  return out;
}

// Backticked names of files (an extension) or folders (a trailing /), in order.
std::vector<std::string> named_paths(const std::string& text) {
  const std::regex tick("`([^`]+)`");
  const std::regex path(R"(^[A-Za-z0-9_./<>-]+(\.(cpp|hpp|md|txt|json)|/)$)");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tick); it != std::sregex_iterator();
       ++it)
    if (std::regex_match((*it)[1].str(), path)) out.push_back((*it)[1]);
  return out;
}

// Where a named path lies: from the repository, solver/ or the solver's headers; a bare file
// name beside the previous path; a path with a <placeholder> by its folder before it. Empty if
// nowhere.
fs::path resolve(const std::string& name, const fs::path& previous_dir) {
  std::string n = name;
  if (const size_t p = n.find('<'); p != std::string::npos) {
    const size_t slash = n.rfind('/', p);
    n = slash == std::string::npos ? "" : n.substr(0, slash + 1);
  }
  std::vector<fs::path> bases{kRoot, kRoot / "solver", kRoot / "solver/include/valvesph/solver"};
  if (name.find('/') == std::string::npos && !previous_dir.empty()) bases = {previous_dir};
  for (const fs::path& b : bases)
    if (fs::exists(b / n)) return b / n;
  return {};
}

TEST(EngineChecklists, NamedFilesExist) {
  const std::vector<Checklist> lists = checklists(read_text(kRoot / "solver/ENGINE.md"));
  ASSERT_GE(lists.size(), 5u) << "solver/ENGINE.md: the checklists were not found";
  for (const Checklist& c : lists) {
    const std::vector<std::string> names = named_paths(c.text);
    EXPECT_FALSE(names.empty()) << "checklist '" << c.name << "' names no file";
    fs::path previous;
    for (const std::string& n : names) {
      const fs::path p = resolve(n, previous);
      EXPECT_FALSE(p.empty()) << "checklist '" << c.name << "' names `" << n
                              << "`, which is not in the tree";
      if (!p.empty()) previous = fs::is_directory(p) ? p : p.parent_path();
    }
  }
}

TEST(EngineChecklists, AFluidTermTouchesAtMostFourFiles) {
  const std::vector<Checklist> lists = checklists(read_text(kRoot / "solver/ENGINE.md"));
  const Checklist* term = nullptr;
  for (const Checklist& c : lists)
    if (c.name == "Add a fluid pair term") term = &c;
  ASSERT_NE(term, nullptr) << "solver/ENGINE.md has no checklist 'Add a fluid pair term'";
  std::set<std::string> files;  // the solver's files: not folders, not tests
  for (const std::string& n : named_paths(term->text))
    if (n.back() != '/' && n.rfind("tests/", 0) != 0) files.insert(n);
  EXPECT_LE(files.size(), 4u) << "adding a fluid term touches " << files.size() << " files";
  EXPECT_GE(files.size(), 1u);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(term->text, m, std::regex(R"(^ \((\d+) files\))")))
      << "the checklist does not say how many files: " << term->text;
  EXPECT_EQ(std::stoul(m[1]), files.size()) << "the checklist's count disagrees with its files";
}

// Each header in fluid/ with a pair functor (`static ... pair(`) is included by the fused loop.
TEST(EngineChecklists, EveryPairTermHeaderIsUsedByThePairLoop) {
  const fs::path dir = kRoot / "solver/include/valvesph/solver/fluid";
  const std::string loop = read_text(kRoot / "solver/src/fluid/fluid_pairs.cpp");
  const std::regex functor(R"(static\s+[A-Za-z_]+\s+pair\s*\()");
  int n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".hpp" || !std::regex_search(read_text(e.path()), functor))
      continue;
    ++n;
    const std::string inc = "#include \"valvesph/solver/fluid/" + e.path().filename().string();
    EXPECT_NE(loop.find(inc), std::string::npos)
        << e.path().filename() << " has a pair functor that src/fluid/fluid_pairs.cpp does not use";
  }
  EXPECT_GE(n, 6) << "continuity, pressure, two viscosities, SPS and diffusion";
}

}  // namespace
