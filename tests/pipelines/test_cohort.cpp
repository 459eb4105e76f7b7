#include <gtest/gtest.h>

#include "pipeline_test_util.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/pipelines/cohort.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

std::string error_of(const fs::path& csv) {
  try {
    read_cohort(csv);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PipeCohort, ResolvesRowsAgainstTheCsvFolder) {
  fs::path d = fresh_dir("cohort_ok");
  fs::create_directories(d / "cases");
  write_case(d / "cases", "p01");
  write_case(d / "cases", "p02");
  std::ofstream(d / "c.csv")
      << "# a comment, \"quoted\"\ngroup , case\n\nA,cases/p01.json\nB, \"cases/p02.json\"\n";
  auto rows = read_cohort(d / "c.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].row, 1);
  EXPECT_EQ(rows[1].row, 2);
  EXPECT_EQ(rows[1].line, 5);
  EXPECT_EQ(rows[0].case_file, d / "cases/p01.json");
  EXPECT_EQ(rows[1].case_id, "p02");
  fs::remove_all(d);
}

TEST(PipeCohort, RejectsMissingFilesDuplicateIdsAndBadHeaders) {
  fs::path d = fresh_dir("cohort_bad");
  write_case(d, "p01");
  const std::string csv = (d / "c.csv").string();
  EXPECT_EQ(error_of(d / "none.csv"), (d / "none.csv").string() + ": cohort file does not exist");
  std::ofstream(d / "c.csv") << "case\np01.json\nmissing.json\n";
  EXPECT_EQ(error_of(d / "c.csv"),
            csv + ":3: " + (d / "missing.json").string() + ": case file does not exist");
  fs::copy_file(d / "p01.json", d / "copy.json");
  std::ofstream(d / "c.csv") << "case\np01.json\ncopy.json\n";
  EXPECT_EQ(error_of(d / "c.csv"), csv + ":3: case id 'p01' of " + (d / "copy.json").string() +
                                       " is also the id of " + (d / "p01.json").string() +
                                       " (line 2)");
  std::ofstream(d / "c.csv") << "file\np01.json\n";
  EXPECT_EQ(error_of(d / "c.csv"), csv + ":1: the header needs a 'case' column, got 'file'");
  std::ofstream(d / "c.csv") << "case\n";
  EXPECT_EQ(error_of(d / "c.csv"), csv + ": no cases listed");
  std::ofstream(d / "c.csv") << "group,case\nA,\n";
  EXPECT_EQ(error_of(d / "c.csv"), csv + ":2: no case file in column 'case'");
  fs::remove_all(d);
}

TEST(PipeCohort, UnreadableCaseIsKeptWithItsError) {
  fs::path d = fresh_dir("cohort_unreadable");
  write_case(d, "p01");
  std::ofstream(d / "bad.json") << "{\"id\": ";
  std::ofstream(d / "c.csv") << "case\np01.json\nbad.json\n";
  auto rows = read_cohort(d / "c.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[1].case_id.empty());
  EXPECT_NE(rows[1].load_error.find("invalid JSON"), std::string::npos) << rows[1].load_error;
  fs::remove_all(d);
}
