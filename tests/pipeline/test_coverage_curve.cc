// Exploration speed from a coverage curve, against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/pipeline/coverage_curve.h"

namespace foresight {
namespace {

TEST(CoverageCurve, AreaTimesToCoverageAndStallsMatchHandComputedValues) {
  // 0 -> 0.2 over [0, 10], 0.2 -> 0.8 over [10, 20], flat 0.8 over [20, 50], 0.8 -> 1 over [50, 60].
  const CoverageCurve c = {{0, 0.0}, {10, 0.2}, {20, 0.8}, {30, 0.8}, {40, 0.8005}, {50, 0.8}, {60, 1.0}};
  // Trapezoids: 1 + 5 + 8 + 8.0025 + 8.0025 + 9 = 39.005 over 60 s.
  EXPECT_NEAR(coverageAuc(c), 39.005 / 60.0, 1e-12);
  // The first 15 s: 1 + 0.5 (0.2 + 0.5) · 5 = 2.75.
  EXPECT_NEAR(coverageAuc(c, 15.0), 2.75 / 15.0, 1e-12);
  EXPECT_NEAR(coverageAuc(c, 1000.0), coverageAuc(c), 1e-12);  // a window past the end
  EXPECT_NEAR(timeToCoverage(c, 0.5), 15.0, 1e-12);
  EXPECT_NEAR(timeToCoverage(c, 0.2), 10.0, 1e-12);
  EXPECT_NEAR(timeToCoverage(c, 0.9), 55.0, 1e-12);
  EXPECT_TRUE(std::isnan(timeToCoverage(c, 1.01)));
  // 20 s to 50 s without a gain above 0.001 (the 0.0005 wobble is not progress), below 0.9.
  EXPECT_NEAR(longestStall(c, 0.9, 0.001), 30.0, 1e-12);
  // Below 0.75 nothing stalls: the flat part is above.
  EXPECT_EQ(longestStall(c, 0.75, 0.001), 0.0);
  // A curve whose first sample comes late is held at its first value before it.
  EXPECT_NEAR(coverageAuc({{10, 0.5}, {20, 0.5}}), 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(coverageAuc({})));
}

}  // namespace
}  // namespace foresight
