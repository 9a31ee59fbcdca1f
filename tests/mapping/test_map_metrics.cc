// Map metrics on hand-built ground truth and maps: exact counts, NaN for empty denominators.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "foresight/common/random.h"
#include "foresight/mapping/map_metrics.h"
#include "foresight/mapping/map_views.h"

namespace foresight {
namespace {

// Ground truth of 10 voxels in a row: 0-5 explorable free, 6-8 explorable occupied (class wall,
// wall, chair), 9 not explorable.
GroundTruth rowTruth() {
  GroundTruth gt;
  gt.occupancy.box.origin = Vec3i(0, 0, 0);
  gt.occupancy.box.dims = Vec3i(10, 1, 1);
  gt.occupancy.occupied = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1};
  gt.occupancy.label = {0, 0, 0, 0, 0, 0, 3, 3, 5, 3};
  gt.explorable.assign(10, Explorable::kFree);
  for (int i = 6; i < 9; ++i) gt.explorable[size_t(i)] = Explorable::kOccupied;
  gt.explorable[9] = Explorable::kNo;
  return gt;
}

class HandMap : public VoxelStateQuery {
 public:
  std::map<int, std::pair<VoxelState, uint8_t>> voxels;
  bool labelled = false;
  VoxelState state(const Vec3i& v) const override {
    const auto it = voxels.find(v.x());
    return it == voxels.end() ? VoxelState::kUnknown : it->second.first;
  }
  uint8_t label(const Vec3i& v) const override {
    const auto it = voxels.find(v.x());
    return it == voxels.end() ? 255 : it->second.second;
  }
  bool hasLabels() const override { return labelled; }
};

TEST(MapMetrics, ExactCountsOnAHandBuiltMap) {
  const GroundTruth gt = rowTruth();
  HandMap m;
  m.labelled = true;
  // Free 0-3 right, 4 wrongly occupied, 5 unknown; 6 right (wall), 7 wrongly free, 8 occupied
  // but labelled wall instead of chair; 9 (not explorable) occupied: ignored.
  for (int i = 0; i < 4; ++i) m.voxels[i] = {VoxelState::kFree, 255};
  m.voxels[4] = {VoxelState::kOccupied, 3};
  m.voxels[6] = {VoxelState::kOccupied, 3};
  m.voxels[7] = {VoxelState::kFree, 255};
  m.voxels[8] = {VoxelState::kOccupied, 3};
  m.voxels[9] = {VoxelState::kOccupied, 3};
  const MapMetrics r = computeMapMetrics(m, gt);
  EXPECT_EQ(r.explorable, 9);
  EXPECT_EQ(r.explorable_free, 6);
  EXPECT_EQ(r.explorable_occupied, 3);
  EXPECT_EQ(r.tp_free, 4);
  EXPECT_EQ(r.fp_free, 1);
  EXPECT_EQ(r.tp_occupied, 2);
  EXPECT_EQ(r.fp_occupied, 1);
  EXPECT_EQ(r.unknown, 1);
  EXPECT_DOUBLE_EQ(r.precision_free, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(r.recall_occupied, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.recall_occupied_all, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.coverage, 6.0 / 9.0);
  EXPECT_DOUBLE_EQ(r.observed_fraction, 8.0 / 9.0);
  EXPECT_DOUBLE_EQ(r.iou_occupied, 2.0 / (2.0 + 1.0 + 1.0));
  // Wall: TP 6, FP 4 and 8, FN 7 -> 1/4. Chair: FN 8 -> 0. Others empty -> NaN.
  EXPECT_DOUBLE_EQ(r.class_iou[size_t(SemanticClass::kWall)], 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(r.class_iou[size_t(SemanticClass::kChair)], 0.0);
  EXPECT_TRUE(std::isnan(r.class_iou[size_t(SemanticClass::kSofa)]));
  EXPECT_DOUBLE_EQ(r.miou, (0.25 + 0.0) / 2.0);
}

TEST(MapMetrics, EmptyDenominatorsAreNaN) {
  const GroundTruth gt = rowTruth();
  const HandMap empty;
  const MapMetrics r = computeMapMetrics(empty, gt);
  EXPECT_TRUE(std::isnan(r.precision_free)) << "no voxel called free";
  EXPECT_TRUE(std::isnan(r.recall_occupied)) << "no occupied voxel observed";
  EXPECT_DOUBLE_EQ(r.recall_occupied_all, 0.0);
  EXPECT_DOUBLE_EQ(r.coverage, 0.0);
  EXPECT_TRUE(std::isnan(r.miou)) << "the map has no classes";
  // Excluding every voxel empties all denominators.
  const MapMetrics none = computeMapMetrics(empty, gt, [](const Vec3i&) { return true; });
  EXPECT_EQ(none.explorable, 0);
  EXPECT_TRUE(std::isnan(none.coverage));
  EXPECT_TRUE(std::isnan(none.iou_occupied));
}

TEST(MapMetrics, ExcludeDropsVoxelsFromEveryCount) {
  const GroundTruth gt = rowTruth();
  HandMap m;
  for (int i = 0; i < 9; ++i) m.voxels[i] = {i < 6 ? VoxelState::kFree : VoxelState::kOccupied, 3};
  const MapMetrics r = computeMapMetrics(m, gt, [](const Vec3i& v) { return v.x() < 3; });
  EXPECT_EQ(r.explorable, 6);
  EXPECT_EQ(r.tp_free, 3);
  EXPECT_EQ(r.tp_occupied, 3);
  EXPECT_DOUBLE_EQ(r.coverage, 1.0);
}

// Answers state() (and labels) only: computeMapMetrics through the default rowStates, the
// voxel-by-voxel path the maps' row overrides must agree with.
class PerVoxel : public VoxelStateQuery {
 public:
  explicit PerVoxel(const VoxelStateQuery& q) : q_(q) {}
  VoxelState state(const Vec3i& v) const override { return q_.state(v); }
  uint8_t label(const Vec3i& v) const override { return q_.label(v); }
  bool hasLabels() const override { return q_.hasLabels(); }

 private:
  const VoxelStateQuery& q_;
};

TEST(MapMetrics, RowQueriesOfEveryMapAndViewGiveThePerVoxelCounts) {
  // A box over several blocks, negative indices included; random truth, measured and
  // predicted maps with gaps (unallocated blocks, unobserved and unfused voxels).
  GroundTruth gt;
  VoxelBox& box = gt.occupancy.box;
  box.origin = Vec3i(-21, -5, -3);
  box.dims = Vec3i(53, 37, 23);
  Rng rng(11);
  gt.occupancy.occupied.resize(size_t(box.count()));
  gt.occupancy.label.resize(size_t(box.count()));
  gt.explorable.resize(size_t(box.count()));
  for (int64_t l = 0; l < box.count(); ++l) {
    const uint64_t r = rng.next() % 10;
    gt.explorable[size_t(l)] = r < 3 ? Explorable::kNo : r < 8 ? Explorable::kFree : Explorable::kOccupied;
    gt.occupancy.occupied[size_t(l)] = gt.explorable[size_t(l)] == Explorable::kOccupied;
    gt.occupancy.label[size_t(l)] = uint8_t(1 + rng.next() % 10);
  }
  TsdfMap measured{TsdfMapConfig{}};
  FusionConfig fc;
  PredictedMap predicted(measured.config().voxel_size_m, fc);
  std::vector<VoxelPrediction> fused;
  for (int k = 0; k < 40000; ++k) {
    const Vec3i v = box.origin + Vec3i(int(rng.next() % 40), int(rng.next() % 37), int(rng.next() % 23));
    if (k % 3 != 0) {
      TsdfVoxel& x = measured.layer().allocateVoxel(v);
      x.weight = rng.next() % 4 == 0 ? 0.0f : 1.0f;
      x.distance = float(rng.uniform(-0.3, 0.3));
    }
    if (k % 2 == 0) {
      fused.push_back({v, float(rng.uniform(0.0, 1.0)), uint8_t(1 + rng.next() % 10), 0.0f});
    }
  }
  predicted.fuse(fused);
  std::vector<std::unique_ptr<MapView>> views;
  for (const MapViewKind k : {MapViewKind::kMeasured, MapViewKind::kPredicted,
                              MapViewKind::kHierarchical, MapViewKind::kHierarchical2}) {
    views.push_back(std::make_unique<MapView>(k, &measured, &predicted, 0.55, MeasuredRule::kScoring));
  }
  std::vector<const VoxelStateQuery*> queries = {&measured, &predicted};
  for (const auto& v : views) queries.push_back(v.get());
  for (const VoxelStateQuery* q : queries) {
    const MapMetrics fast = computeMapMetrics(*q, gt);
    const MapMetrics ref = computeMapMetrics(PerVoxel(*q), gt);
    EXPECT_EQ(fast.explorable, ref.explorable);
    EXPECT_EQ(fast.tp_free, ref.tp_free);
    EXPECT_EQ(fast.fp_free, ref.fp_free);
    EXPECT_EQ(fast.tp_occupied, ref.tp_occupied);
    EXPECT_EQ(fast.fp_occupied, ref.fp_occupied);
    EXPECT_EQ(fast.unknown, ref.unknown);
    for (int c = 0; c < kNumSemanticClasses; ++c) {
      const double a = fast.class_iou[size_t(c)], b = ref.class_iou[size_t(c)];
      EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << "class " << c;
    }
    EXPECT_GT(ref.tp_free + ref.fp_free + ref.tp_occupied + ref.fp_occupied, 1000);
    EXPECT_GT(ref.unknown, 1000);
    // And rowStates itself, voxel by voxel, on rows that start and end inside blocks.
    std::vector<VoxelState> row(53);
    for (int y = -5; y < 32; y += 3) {
      const Vec3i first(-19, y, 4);
      q->rowStates(first, 47, row.data());
      for (int k = 0; k < 47; ++k) ASSERT_EQ(row[size_t(k)], q->state(first + Vec3i(k, 0, 0)));
    }
  }
}

}  // namespace
}  // namespace foresight
