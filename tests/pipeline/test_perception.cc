// The one perception step (camera → TSDF → scene completion at its rate → predicted maps) and the
// rate scheduler every loop shares.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/mapping/map_serialization.h"
#include "foresight/pipeline/perception.h"
#include "foresight/pipeline/rate_schedule.h"
#include "foresight/scenes/house_generator.h"

namespace foresight {
namespace {

TEST(RateSchedule, IsDueOncePerPeriodAtTheFirstLoopTimePastIt) {
  RateSchedule every_second(1.0);
  std::vector<int> due;
  for (int k = 0; k <= 35; ++k) {
    if (every_second.due(k * 0.1)) due.push_back(k);  // k · 0.1 is inexact: 1 ns of slack
  }
  EXPECT_EQ(due, (std::vector<int>{0, 10, 20, 30}));
  // A period that is not a multiple of the loop's: due at the first step past each time.
  RateSchedule odd(0.25, 0.25);
  due.clear();
  for (int k = 0; k <= 10; ++k) {
    if (odd.due(k * 0.1)) due.push_back(k);
  }
  EXPECT_EQ(due, (std::vector<int>{3, 5, 8, 10}));
}

ForesightConfig smallCameraConfig() {
  ForesightConfig c;
  c.scene.generator.preset = HousePreset::kApartment;
  c.camera.intrinsics = CameraIntrinsics::fromHorizontalFov(160, 120, M_PI / 2);
  c.camera.num_threads = 1;
  c.mapping.integrator.num_threads = 1;
  c.seed = 5;
  return c;
}

TEST(Perception, EachStepRendersAndIntegratesExactlyAsAHandWrittenLoop) {
  const ForesightConfig c = smallCameraConfig();
  const Scene scene = generateHouse(c.scene.generator, 1);
  TsdfMap measured(c.mapping.mapConfig(c.ground_truth.voxel_size_m));
  Perception perception(scene, c, &measured, nullptr, {});
  // The reference: the camera and the integrator called by hand with the same seeds.
  TsdfMap reference(c.mapping.mapConfig(c.ground_truth.voxel_size_m));
  const RgbdCamera camera(scene, c.camera);
  const ProjectiveTsdfIntegrator integrator(c.mapping.integrator, c.camera.intrinsics);
  RgbdFrame frame;
  for (int k = 0; k < 4; ++k) {
    Transform T_W_B = scene.T_W_start;
    T_W_B.linear() = T_W_B.linear() * Eigen::AngleAxisd(0.4 * k, Vec3d::UnitZ()).toRotationMatrix();
    EXPECT_FALSE(perception.step(T_W_B, 0.1 * k, k));  // no predictor: never runs a model
    camera.renderInto(T_W_B * c.camera.T_B_C, c.seed, uint64_t(k), &frame);
    frame.time_s = 0.1 * k;
    integrator.integrate(frame, &reference);
    EXPECT_EQ(perception.frame().depth.data, frame.depth.data) << "frame " << k;
    EXPECT_EQ(perception.frame().time_s, frame.time_s);
  }
  EXPECT_GT(measured.layer().numBlocks(), 0u);
  EXPECT_EQ(serializeTsdfMap(measured), serializeTsdfMap(reference));
  EXPECT_EQ(perception.sscRuns(), 0);
}

}  // namespace
}  // namespace foresight
