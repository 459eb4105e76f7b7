#include <gtest/gtest.h>

#include "valvesph/core/check.hpp"
#include "valvesph/core/units.hpp"

using namespace vsph;

TEST(Units, LengthsToSi) {
  EXPECT_DOUBLE_EQ(units::to_si(12.5, "mm"), 0.0125);
  EXPECT_DOUBLE_EQ(units::to_si(4.06, "cm"), 0.0406);
  EXPECT_DOUBLE_EQ(units::to_si(1.0, "m"), 1.0);
}

TEST(Units, PressuresAndTimes) {
  // 1 mmHg = 133.322387415 Pa (conventional millimetre of mercury).
  EXPECT_NEAR(units::to_si(120.0, "mmHg"), 15998.686, 1e-3);
  EXPECT_DOUBLE_EQ(units::to_si(2.5, "kPa"), 2500.0);
  EXPECT_DOUBLE_EQ(units::to_si(800.0, "ms"), 0.8);
  EXPECT_NEAR(units::from_si(15998.686, "mmHg"), 120.0, 1e-5);
}

TEST(Units, ConvertChecksDimension) {
  EXPECT_NEAR(units::convert(9.27, "mmHg", "kPa"), 1.2359, 1e-4);
  EXPECT_DOUBLE_EQ(units::convert(3.43, "cm^2", "mm^2"), 343.0);
  EXPECT_NEAR(units::convert(5.0, "L/min", "mL/s"), 83.3333, 1e-3);
  EXPECT_THROW(units::convert(1.0, "mm", "Pa"), Error);
  EXPECT_THROW(units::lookup("furlong"), Error);
}
