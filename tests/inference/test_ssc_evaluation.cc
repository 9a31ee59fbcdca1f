// SSC metrics on hand-made volumes, and ground-truth labels on the coarse grid.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scenes.h"
#include "foresight/inference/ssc_evaluation.h"
#include "foresight/inference/scene_completion_model.h"
#include "foresight/inference/ssc_predictor.h"

namespace foresight {
namespace {

TEST(SscEvaluation, CountsAndScoresFollowTheirDefinitions) {
  // truth:     0 3 3 5 255 3 0 7
  // predicted: 0 3 0 5   3 5 3 7
  // mask:      1 1 1 1   1 1 1 0
  const std::vector<uint8_t> truth = {0, 3, 3, 5, 255, 3, 0, 7};
  const std::vector<uint8_t> pred = {0, 3, 0, 5, 3, 5, 3, 7};
  const std::vector<uint8_t> mask = {1, 1, 1, 1, 1, 1, 1, 0};
  SscConfusion c;
  c.add(pred, truth, mask);
  EXPECT_EQ(c.evaluated, 6);  // 255 and the unmasked voxel are ignored
  // SC: occupied truth {1,2,3,5}, predicted occupied {1,3,5,6}: tp 3 (1,3,5), fp 1 (6), fn 1 (2).
  EXPECT_EQ(c.sc_tp, 3);
  EXPECT_EQ(c.sc_fp, 1);
  EXPECT_EQ(c.sc_fn, 1);
  const SscScores s = scoreSsc(c);
  EXPECT_DOUBLE_EQ(s.sc_precision, 0.75);
  EXPECT_DOUBLE_EQ(s.sc_recall, 0.75);
  EXPECT_DOUBLE_EQ(s.sc_iou, 3.0 / 5.0);
  // Predicted empty {0, 2}: truly empty 0, occupied 2 → free precision 1/2.
  EXPECT_DOUBLE_EQ(s.free_precision, 0.5);
  // wall (3): truth at 1,2,5; predicted at 1,6 → tp 1, fp 1, fn 2 → 1/4.
  EXPECT_DOUBLE_EQ(s.class_iou[3], 0.25);
  // chair (5): truth at 3; predicted at 3,5 → tp 1, fp 1 → 1/2.
  EXPECT_DOUBLE_EQ(s.class_iou[5], 0.5);
  // empty (0): truth at 0,6; predicted at 0,2 → tp 1, fp 1, fn 1 → 1/3.
  EXPECT_DOUBLE_EQ(s.class_iou[0], 1.0 / 3.0);
  EXPECT_TRUE(std::isnan(s.class_iou[7]));  // sofa only outside the mask
  EXPECT_EQ(s.classes_present, 2);
  EXPECT_DOUBLE_EQ(s.miou, (0.25 + 0.5) / 2);
}

TEST(SscEvaluation, SummingTwoFramesEqualsOneFrameOfBoth) {
  const std::vector<uint8_t> t1 = {0, 3, 5}, p1 = {3, 3, 0}, t2 = {5, 5, 0}, p2 = {5, 0, 0};
  const std::vector<uint8_t> m = {1, 1, 1};
  SscConfusion a, b;
  a.add(p1, t1, m);
  b.add(p2, t2, m);
  a.add(b);
  SscConfusion ref;
  ref.add({3, 3, 0, 5, 0, 0}, {0, 3, 5, 5, 5, 0}, {1, 1, 1, 1, 1, 1});
  EXPECT_EQ(a.sc_tp, ref.sc_tp);
  EXPECT_EQ(a.sc_fp, ref.sc_fp);
  EXPECT_EQ(a.sc_fn, ref.sc_fn);
  EXPECT_EQ(a.tp, ref.tp);
  EXPECT_EQ(a.fp, ref.fp);
  EXPECT_EQ(a.fn, ref.fn);
}

TEST(SscEvaluation, EmptyDenominatorsAreNaN) {
  const SscScores s = scoreSsc(SscConfusion{});
  EXPECT_TRUE(std::isnan(s.sc_iou));
  EXPECT_TRUE(std::isnan(s.sc_precision));
  EXPECT_TRUE(std::isnan(s.free_precision));
  EXPECT_TRUE(std::isnan(s.miou));
}

TEST(SscEvaluation, GroundTruthLabelsOnTheCoarseGrid) {
  // A closed room 4 × 4 × 2.4 m (walls 0.16 m) with a 0.8 m cube of furniture.
  using test::boxObject;
  const Scene scene = test::sceneOf(
      "room",
      {boxObject("floor", SemanticClass::kFloor, {-0.16, -0.16, -0.16}, {4.16, 4.16, 0}),
       boxObject("ceiling", SemanticClass::kCeiling, {-0.16, -0.16, 2.4}, {4.16, 4.16, 2.56}),
       boxObject("w0", SemanticClass::kWall, {-0.16, -0.16, 0}, {0, 4.16, 2.4}),
       boxObject("w1", SemanticClass::kWall, {4.0, -0.16, 0}, {4.16, 4.16, 2.4}),
       boxObject("w2", SemanticClass::kWall, {0, -0.16, 0}, {4.0, 0, 2.4}),
       boxObject("w3", SemanticClass::kWall, {0, 4.0, 0}, {4.0, 4.16, 2.4}),
       boxObject("cube", SemanticClass::kFurniture, {1.6, 1.6, 0}, {2.4, 2.4, 0.8})},
      {-0.16, -0.16, -0.16}, {4.16, 4.16, 2.56});
  Scene s = scene;
  s.T_W_start.translation() = Vec3d(0.5, 0.5, 1.0);
  const GroundTruth gt = computeGroundTruth(s, GroundTruthConfig{});
  // A volume with a = +x, c = +y over x, y in [-0.8, 4.0), z in [-0.08, 2.8).
  const SscVolume vol(Vec3d(-0.8, -0.8, -0.08), {0, 2, 1}, {1, 1, 1}, 0.02);
  ASSERT_TRUE(vol.alignedTo(0.08));
  const std::vector<uint8_t> labels = coarseLabelsFromGroundTruth(vol, gt);
  auto labelAt = [&](const Vec3d& p) {
    for (int64_t l = 0; l < kSscCoarseCount; ++l) {
      if (vol.mapVoxelOf(SscVolume::coarseFromIndex(l)) == voxelIndexOf(p, 0.08)) {
        return int(labels[size_t(l)]);
      }
    }
    return -1;
  };
  EXPECT_EQ(labelAt({1.0, 1.0, 1.0}), 0);                                 // free room air
  EXPECT_EQ(labelAt({2.0, 2.0, 0.76}), int(SemanticClass::kFurniture));   // cube top layer
  EXPECT_EQ(labelAt({2.0, 2.0, 0.4}), kUnknownLabel);                     // buried in the cube
  EXPECT_EQ(labelAt({1.0, 1.0, -0.04}), int(SemanticClass::kFloor));      // floor surface
  EXPECT_EQ(labelAt({-0.04, 1.0, 1.0}), int(SemanticClass::kWall));       // wall surface
  EXPECT_EQ(labelAt({-0.5, 1.0, 1.0}), kUnknownLabel);                    // outside the room
}

TEST(SceneCompletionModelConfig, RejectsUnknownModelsAndMissingWeights) {
  SceneCompletionModelConfig c;
  EXPECT_NO_THROW(c.validate("ssc"));
  c.model = "sscnet";
  EXPECT_THROW(c.validate("ssc"), std::invalid_argument);
  c.model = "palnet";
  EXPECT_THROW(c.validate("ssc"), std::invalid_argument);
  c.weights = "w.pt";
  EXPECT_NO_THROW(c.validate("ssc"));
}

TEST(FusionInputs, TheViewRegionHandsOnlyVoxelsInViewAndTheVolumeRegionAll) {
  const SscVolume vol(Vec3d(-0.8, -0.8, -0.08), {0, 2, 1}, {1, 1, 1}, 0.02);
  SscPrediction p{vol, std::vector<float>(size_t(kNumSemanticClasses * kSscCoarseCount), 0.0f),
                  std::vector<uint8_t>(size_t(kSscCoarseCount), 0)};
  // Voxel 7: 70 % sofa; voxel 11: 90 % empty; voxel 20: sofa but out of view.
  auto setP = [&](int64_t l, int cls, float v) { p.probabilities[size_t(cls * kSscCoarseCount + l)] = v; };
  setP(7, 0, 0.3f);
  setP(7, int(SemanticClass::kSofa), 0.6f);
  setP(7, int(SemanticClass::kTable), 0.1f);
  setP(11, 0, 0.9f);
  setP(11, int(SemanticClass::kWall), 0.1f);
  setP(20, int(SemanticClass::kSofa), 1.0f);
  p.in_view[7] = p.in_view[11] = 1;
  const Vec3d cam(0.0, 0.0, 1.0);
  const auto in = fusionInputs(p, cam, FusionRegion::kView);
  ASSERT_EQ(in.size(), 2u);
  EXPECT_EQ(in[0].voxel, vol.mapVoxelOf(SscVolume::coarseFromIndex(7)));
  EXPECT_NEAR(in[0].p_occupied, 0.7f, 1e-6);
  EXPECT_EQ(in[0].occupied_class, uint8_t(SemanticClass::kSofa));
  EXPECT_NEAR(in[0].distance_m, (vol.coarseCenter_W(SscVolume::coarseFromIndex(7)) - cam).norm(), 1e-5);
  EXPECT_NEAR(in[1].p_occupied, 0.1f, 1e-6);
  EXPECT_EQ(in[1].occupied_class, uint8_t(SemanticClass::kWall));
  // The whole volume: every coarse voxel once, in index order, out-of-view voxel 20 included —
  // the fusion writes voxels the camera did not see.
  const auto all = fusionInputs(p, cam, FusionRegion::kVolume);
  ASSERT_EQ(int64_t(all.size()), kSscCoarseCount);
  for (int64_t l : {int64_t(7), int64_t(11), int64_t(20)}) {
    EXPECT_EQ(all[size_t(l)].voxel, vol.mapVoxelOf(SscVolume::coarseFromIndex(l)));
  }
  EXPECT_EQ(all[7].voxel, in[0].voxel);
  EXPECT_NEAR(all[20].p_occupied, 1.0f, 1e-6);
  EXPECT_EQ(all[20].occupied_class, uint8_t(SemanticClass::kSofa));
  PredictedMap view_map(0.08, FusionConfig{}), volume_map(0.08, FusionConfig{});
  view_map.fuse(in);
  volume_map.fuse(all);
  EXPECT_FALSE(view_map.observed(all[20].voxel));
  EXPECT_TRUE(volume_map.observed(all[20].voxel));
  EXPECT_EQ(volume_map.state(all[20].voxel), VoxelState::kOccupied);
  EXPECT_EQ(volume_map.observedVoxelCount(), size_t(kSscCoarseCount));
}

TEST(Softmax, ProbabilitiesSumToOneAndKeepTheOrder) {
  // [class][voxel], 3 classes × 2 voxels: voxel 0 has logits {1, 0.5, 0.5}, voxel 1 {-2, 0.5, 30}.
  std::vector<float> x = {1.0f, -2.0f, 0.5f, 0.5f, 0.5f, 30.0f};
  softmaxOverClasses(x, 3);
  EXPECT_NEAR(x[0] + x[2] + x[4], 1.0, 1e-6);
  EXPECT_NEAR(x[1] + x[3] + x[5], 1.0, 1e-6);
  EXPECT_GT(x[0], x[2]);
  EXPECT_EQ(x[2], x[4]);
  EXPECT_NEAR(x[5], 1.0, 1e-6);
  EXPECT_NEAR(x[0], std::exp(1.0) / (std::exp(1.0) + 2 * std::exp(0.5)), 1e-6);
}

}  // namespace
}  // namespace foresight
