#include <gtest/gtest.h>

#include "hip_grid/rate_counter.hpp"

using hip_grid::RateCounter;

TEST(RateCounter, CountsPerSecondOfItsWindow) {
  RateCounter rates(100.0);
  EXPECT_DOUBLE_EQ(rates.perSecond(10, 102.0), 5.0);
  rates.restart(102.0);
  EXPECT_DOUBLE_EQ(rates.perSecond(3, 102.5), 6.0);
}

TEST(RateCounter, NoTimeNoRate) {
  RateCounter rates(7.0);
  EXPECT_EQ(rates.perSecond(4, 7.0), 0.0);
  EXPECT_EQ(rates.perSecond(4, 6.0), 0.0);  // a clock that went back
}
