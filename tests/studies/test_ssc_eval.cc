// eval-ssc's timing summary: the first call of a network (its allocations) is left out and the
// median reported, so one slow warm-up call does not become the model's speed.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/studies/ssc_eval.h"

namespace foresight {
namespace {

TEST(SscEvalTiming, TheWarmUpCallIsLeftOutAndTheMedianReported) {
  // UNet2d's first forward took ~540 ms against ~10 ms after: the mean of these is 143.25.
  EXPECT_DOUBLE_EQ(warmMedianMs({540, 10, 12, 11}), 11.0);
  EXPECT_DOUBLE_EQ(warmMedianMs({540, 10, 12}), 11.0);  // even count: the middle two's mean
  EXPECT_DOUBLE_EQ(warmMedianMs({540, 10, 30, 12, 11}), 11.5);
  EXPECT_DOUBLE_EQ(warmMedianMs({7}), 7.0);  // one frame: nothing else to report
  EXPECT_TRUE(std::isnan(warmMedianMs({})));
}

}  // namespace
}  // namespace foresight
