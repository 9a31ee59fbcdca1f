// The planner's segments against the vehicle that flies them: every segment a regime's limits
// allow, chained as an episode chains them (each from the previous reference's end, at rest),
// is tracked by the simulated quadrotor under its controller. The camera looks along the
// vehicle's yaw, so a yaw that lags the reference points the camera away from the view the
// planner scored; a large yaw error also throws the position off (SE(3) attitude errors couple).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "foresight/common/random.h"
#include "foresight/pipeline/config.h"
#include "foresight/pipeline/episode.h"
#include "foresight/planning/trajectory_segment.h"
#include "foresight/sim/simulator.h"

namespace foresight {
namespace {

double yawOf(const Mat3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

struct TrackingErrors {
  double yaw_rad = 0, position_m = 0;
};

// Flies `n` random segments of up to `reach` metres with yaw turns up to π, back to back.
TrackingErrors flyRandomSegments(const VehicleLimits& limits, uint64_t seed, int n, double reach) {
  const Scene empty{};
  SimulatorConfig config;
  Transform T0 = Transform::Identity();
  T0.translation() = Vec3d(0, 0, 1.5);
  Simulator sim(empty, config, T0);
  Rng rng(seed);
  TrajectorySegment segment;
  double t0 = 0;
  sim.setReference([&](double t) { return segment.at(t - t0); });
  Vec3d p = T0.translation();
  double yaw = 0;
  TrackingErrors e;
  for (int k = 0; k < n; ++k) {
    // Pure turns, short hops and long flights, as the planner's decisions are.
    const double d = k % 3 == 0 ? 0.0 : (k % 3 == 1 ? rng.uniform(0.1, 0.6) : rng.uniform(1, reach));
    const double azimuth = rng.uniform(-M_PI, M_PI);
    const Vec3d step(d * std::cos(azimuth), d * std::sin(azimuth), rng.uniform(-0.5, 0.5) * d / reach);
    const double turn = (k % 2 == 0 ? 1.0 : -1.0) * rng.uniform(0.3, 1.0) * M_PI;
    segment = TrajectorySegment(p, yaw, p + step, yaw + turn, limits);
    t0 = sim.time();
    const double t_end = t0 + segment.duration();
    while (sim.time() < t_end) {
      sim.step();
      const TrajectoryPoint r = segment.at(sim.time() - t0);
      const VehicleState s = sim.state();
      e.yaw_rad = std::max(e.yaw_rad, std::abs(std::remainder(yawOf(s.R_W_B) - r.yaw_rad, 2 * M_PI)));
      e.position_m = std::max(e.position_m, (s.position_W - r.position_W).norm());
    }
    p = segment.end();
    yaw = segment.endYaw();
  }
  EXPECT_TRUE(sim.collisions().empty());
  EXPECT_EQ(sim.numericalWarnings(), 0);
  return e;
}

// The regimes' limits as the config files set them (planner.limits), the vehicle as default.
VehicleLimits regimeLimits(const std::string& regime) {
  ForesightConfig c = loadConfig(std::string(FORESIGHT_SOURCE_DIR) + "/config/regimes/" + regime);
  return c.planner.limits;
}

// Before the yaw acceleration limit (turns of π in 1.9 s, 5.6 rad/s² asked of ~3.6): 118° and
// 0.22 m. Measured with it: 2.3° and 0.02 m.
TEST(FlightTracking, TheThesisRegimesSegmentsAreTrackedInYawAndPosition) {
  const TrackingErrors e = flyRandomSegments(regimeLimits("thesis.yaml"), 7, 60, 4.0);
  // Within the planner's 0.15 m safety margin with room to spare; the camera within a few
  // degrees of the view that was scored (the field of view is 90°).
  EXPECT_LT(e.position_m, 0.05);
  EXPECT_LT(e.yaw_rad * 180 / M_PI, 5.0);
}

// SC-Explorer's 1.8 rad/s asks at most 1.7 rad/s², within reach: what lagged here was the
// controller, which took the desired angular acceleration as zero (20° behind; 0.3° with the
// reference's yaw acceleration fed forward).
TEST(FlightTracking, TheScExplorerRegimesSegmentsAreTrackedInYawAndPosition) {
  const TrackingErrors e = flyRandomSegments(regimeLimits("sc_explorer.yaml"), 8, 60, 2.5);
  EXPECT_LT(e.position_m, 0.05);
  EXPECT_LT(e.yaw_rad * 180 / M_PI, 3.0);
}

// summary.json's "tracking": nearest-rank quantiles of the per-frame errors, yaw wrapped.
TEST(FlightTracking, TheRecordsStatisticsAreNearestRankQuantilesOfTheFramesErrors) {
  std::vector<TrajectorySample> tr;
  for (int k = 0; k < 20; ++k) {  // position errors 0.01 .. 0.20 m, yaw errors 1 .. 20 degrees
    TrajectorySample p;
    p.position_W = Vec3d(1, 2, 1.5);
    p.ref_position_W = p.position_W + Vec3d(0, 0.01 * (k + 1), 0);
    const double e = (k + 1) * M_PI / 180;
    p.yaw_rad = k % 2 ? M_PI - e / 2 : 0.3 + e;  // odd frames across the ±π seam
    p.ref_yaw_rad = k % 2 ? -M_PI + e / 2 : 0.3;
    tr.push_back(p);
  }
  const TrackingStatistics ts = trackingStatistics(tr);
  EXPECT_NEAR(ts.yaw_error_deg_p50, 10.0, 1e-9);  // rank ceil(0.5 * 20) = 10
  EXPECT_NEAR(ts.yaw_error_deg_p95, 19.0, 1e-9);  // rank 19
  EXPECT_NEAR(ts.yaw_error_deg_max, 20.0, 1e-9);
  EXPECT_NEAR(ts.position_error_m_p50, 0.10, 1e-12);
  EXPECT_NEAR(ts.position_error_m_p95, 0.19, 1e-12);
  EXPECT_NEAR(ts.position_error_m_max, 0.20, 1e-12);
  const TrackingStatistics none = trackingStatistics({});
  EXPECT_EQ(none.yaw_error_deg_max, 0.0);
}

}  // namespace
}  // namespace foresight
