// The viewpoint sampler of `foresight dataset` and `eval-ssc`: every pose valid, the doorway
// share as asked, the tilt spread as asked, and the room-area stream untouched by the doorway
// settings when their share is 0 (older datasets re-render exactly).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "foresight/scenes/ground_truth.h"
#include "foresight/scenes/house_generator.h"
#include "foresight/sim/rgbd_camera.h"
#include "foresight/studies/camera_paths.h"

namespace foresight {
namespace {

struct Fixture {
  Scene scene;
  GroundTruth gt;
  Transform T_B_C = defaultCameraMount();

  Fixture() {
    HouseGeneratorConfig g;
    g.preset = HousePreset::kApartment;
    scene = generateHouse(g, 3);
    gt = computeGroundTruth(scene, GroundTruthConfig{});
  }
  Vec3d body(const Transform& T_W_C) const { return (T_W_C * T_B_C.inverse()).translation(); }
  // Within `reach` of a doorway's opening, horizontally (the sampler's box: reach across the
  // wall, half of it along).
  bool nearDoorway(const Vec3d& p, double reach) const {
    for (const Door& d : scene.doors) {
      const Vec3d size = d.opening.size();
      const int across = size.x() < size.y() ? 0 : 1;
      const double r[2] = {across == 0 ? reach : 0.5 * reach, across == 1 ? reach : 0.5 * reach};
      bool inside = true;
      for (int a = 0; a < 2; ++a) {
        inside = inside && p[a] >= d.opening.min[a] - r[a] - 1e-9 &&
                 p[a] <= d.opening.max[a] + r[a] + 1e-9;
      }
      if (inside) return true;
    }
    return false;
  }
};

TEST(ViewpointSampler, DoorwayPosesLieAtDoorwaysAndPassEveryCheck) {
  const Fixture f;
  ASSERT_GE(f.scene.doors.size(), 2u);
  ViewpointSamplerConfig cfg;
  cfg.doorway_fraction = 1.0;
  cfg.doorway_reach_m = 0.8;
  const auto poses = sampleViewpoints(f.scene, f.gt, f.T_B_C, 200, 5, cfg);
  ASSERT_EQ(poses.size(), 200u);
  for (const Transform& T : poses) {
    const Vec3d p = f.body(T);
    EXPECT_TRUE(f.nearDoorway(p, 0.8)) << p.transpose();
    EXPECT_EQ(f.gt.explorableAt(voxelIndexOf(p, f.gt.occupancy.voxel_size_m)), Explorable::kFree);
    EXPECT_TRUE(f.gt.clearOfOccupied(p, cfg.clearance_m));
    EXPECT_GE(p.z(), cfg.min_height_m);
    EXPECT_LE(p.z(), cfg.max_height_m);
  }
}

TEST(ViewpointSampler, TheDoorwayShareIsWhatWasAskedFor) {
  const Fixture f;
  const int n = 600;
  auto share = [&](double fraction) {
    ViewpointSamplerConfig cfg;
    cfg.doorway_fraction = fraction;
    int near = 0;
    for (const Transform& T : sampleViewpoints(f.scene, f.gt, f.T_B_C, n, 11, cfg)) {
      near += f.nearDoorway(f.body(T), cfg.doorway_reach_m);
    }
    return double(near) / n;
  };
  const double base = share(0.0), quarter = share(0.25);
  // Room-area poses land near a doorway with probability `base`; doorway poses always do.
  const double expected = 0.25 + 0.75 * base;
  const double sd = std::sqrt(expected * (1 - expected) / n);
  EXPECT_LT(base, 0.5);
  EXPECT_NEAR(quarter, expected, 4 * sd) << "base " << base;
}

TEST(ViewpointSampler, AZeroDoorwayShareLeavesTheRoomSamplerAsItWas) {
  const Fixture f;
  ViewpointSamplerConfig a, b;
  b.doorway_reach_m = 2.5;  // no effect while the share is 0
  const auto pa = sampleViewpoints(f.scene, f.gt, f.T_B_C, 50, 9, a);
  const auto pb = sampleViewpoints(f.scene, f.gt, f.T_B_C, 50, 9, b);
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i].matrix(), pb[i].matrix());
  // ... and a share > 0 does change it (the test above would pass on an ignored setting).
  b.doorway_fraction = 0.5;
  const auto pc = sampleViewpoints(f.scene, f.gt, f.T_B_C, 50, 9, b);
  int differ = 0;
  for (size_t i = 0; i < pa.size(); ++i) differ += !pa[i].matrix().isApprox(pc[i].matrix());
  EXPECT_GT(differ, 10);
}

TEST(ViewpointSampler, BodyTiltSpreadsAsConfigured) {
  const Fixture f;
  for (double sigma : {2.0, 7.5}) {
    ViewpointSamplerConfig cfg;
    cfg.tilt_sigma_deg = sigma;
    double sum2 = 0;
    const auto poses = sampleViewpoints(f.scene, f.gt, f.T_B_C, 800, 4, cfg);
    for (const Transform& T : poses) {
      const Eigen::Matrix3d R = (T * f.T_B_C.inverse()).linear();
      // The body's up axis against the world's: its tilt is the roll and pitch combined.
      const double tilt = std::acos(std::clamp(R(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
      sum2 += tilt * tilt;
    }
    // Roll and pitch independent normals (clipped at 3 sigma, which removes < 0.3 %):
    // E[tilt^2] ~ 2 sigma^2 for small angles.
    const double rms = std::sqrt(sum2 / double(poses.size()));
    EXPECT_NEAR(rms, std::sqrt(2.0) * sigma, 0.08 * std::sqrt(2.0) * sigma) << sigma;
  }
}

}  // namespace
}  // namespace foresight
