#include <gtest/gtest.h>

#include "hip_costmap/warning_throttle.hpp"

using hip_costmap::warningKind;
using hip_costmap::WarningThrottle;

TEST(WarningThrottle, EachKindHasItsOwnPeriod) {
  WarningThrottle throttle(5.0);
  std::size_t held = 99;
  const std::string size = warningKind("cloud data holds 12 bytes, expected 40");
  const std::string field = warningKind("cloud has no 'z' field");
  EXPECT_TRUE(throttle.allow(size, 0.0, held));
  EXPECT_EQ(held, 0u);
  // A second, different malformation within the period is logged (one call site's
  // ROS_WARN_THROTTLE held it back).
  EXPECT_TRUE(throttle.allow(field, 1.0, held));
  // The same kind again within its period is held back, whatever its numbers.
  EXPECT_FALSE(throttle.allow(warningKind("cloud data holds 7 bytes, expected 40"), 2.0, held));
  EXPECT_FALSE(throttle.allow(size, 4.9, held));
  // After the period it is logged, with the count held back since.
  EXPECT_TRUE(throttle.allow(size, 5.0, held));
  EXPECT_EQ(held, 2u);
  EXPECT_FALSE(throttle.allow(field, 5.5, held));
}

TEST(WarningThrottle, AKindIsTheTextWithItsNumbersAsHashes) {
  EXPECT_EQ(warningKind("12 of 340 points"), "# of # points");
  EXPECT_NE(warningKind("cloud has no 'x' field"), warningKind("cloud has no 'y' field"));
}
