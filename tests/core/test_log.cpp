#include <gtest/gtest.h>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"

using namespace vsph;

TEST(Log, LevelsFilter) {
  log::set_level(log::Level::Warn);
  testing::internal::CaptureStderr();
  log::info() << "hidden";
  log::warn() << "shown " << 3;
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find("hidden"), std::string::npos);
  EXPECT_NE(err.find("[warn] shown 3"), std::string::npos);
  log::set_level(log::Level::Info);
  EXPECT_THROW(log::parse_level("loud"), Error);
}

TEST(Log, ProgressPrintsPlainLinesWhenNotATerminal) {
  testing::internal::CaptureStderr();  // stderr is a pipe here: plain lines
  {
    Progress p("solver", 0.8, "s", 0.0);
    p.update(0.4, "dt 1e-5 s");
    p.finish();
  }
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("solver 50.0% 0.400/0.800 s"), std::string::npos) << err;
  EXPECT_NE(err.find("ETA"), std::string::npos);
  EXPECT_NE(err.find("dt 1e-5 s"), std::string::npos);
  EXPECT_EQ(err.find('\r'), std::string::npos);
}

TEST(Log, ProgressAfterAResumeCountsOnlyThisRunsRate) {
  testing::internal::CaptureStderr();
  {
    Progress p("solver", 0.8, "s", 0.0);
    p.resume_at(0.7);
    p.update(0.7, "");  // no progress yet in this run: no rate, so no ETA either
  }
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find(" 0 s/s"), std::string::npos) << err;
  EXPECT_NE(err.find("ETA --"), std::string::npos) << err;
}
