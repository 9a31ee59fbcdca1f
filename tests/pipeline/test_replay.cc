// The replay's first-observed times and its voxel file (replay.h), on hand-built maps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "foresight/common/random.h"
#include "foresight/mapping/block_layer.h"
#include "foresight/pipeline/replay.h"
#include "test_paths.h"

namespace foresight {
namespace {

constexpr double kVoxel = 0.08;

VoxelBox box() {
  VoxelBox b;
  b.origin = Vec3i(-4, -4, 0);
  b.dims = Vec3i(40, 40, 20);
  return b;
}

void observe(TsdfMap* map, const Vec3i& v, float distance) {
  TsdfVoxel& x = map->layer().allocateVoxel(v);
  x.distance = distance;
  x.weight = 1.0f;
}

TEST(ObservationTimes, EachVoxelKeepsTheTimeItWasFirstObserved) {
  TsdfMapConfig mc;
  mc.voxel_size_m = kVoxel;
  TsdfMap measured(mc);
  ObservationTimes times(box());
  const Vec3i a(1, 2, 3), b(30, 5, 7), outside(100, 0, 0);
  observe(&measured, a, 0.0f);          // occupied
  observe(&measured, outside, 0.0f);    // outside the box: never stamped
  measured.layer().allocateVoxel(b);    // allocated, weight 0: not observed
  times.update(1.0, measured, nullptr);
  EXPECT_EQ(times.measuredTime(a), 1.0f);
  EXPECT_TRUE(std::isinf(times.measuredTime(b)));
  EXPECT_TRUE(std::isinf(times.measuredTime(outside)));
  observe(&measured, b, 0.3f);          // free, observed at t = 2
  times.update(2.0, measured, nullptr);
  EXPECT_EQ(times.measuredTime(a), 1.0f) << "a later update keeps the first time";
  EXPECT_EQ(times.measuredTime(b), 2.0f);

  // The replay draws the occupied voxels (the scoring rule) inside the box, with their times.
  const ReplayVoxels v = collectReplayVoxels(measured, nullptr, times, 5.0);
  ASSERT_EQ(v.measured.size(), 1u);
  EXPECT_EQ(v.measured[0].voxel, a);
  EXPECT_EQ(v.measured[0].time_s, 1.0f);
  EXPECT_TRUE(v.predicted.empty());
}

// The whole-map pass against its definition, voxel by voxel: random observations over blocks
// inside, straddling (negative indices included) and outside the box, over several updates.
TEST(ObservationTimes, MatchesAVoxelByVoxelReferenceOnBlocksAcrossTheBoxBorder) {
  TsdfMapConfig mc;
  mc.voxel_size_m = kVoxel;
  TsdfMap measured(mc);
  FusionConfig fc;
  PredictedMap predicted(kVoxel, fc);
  const VoxelBox b = box();
  ObservationTimes times(b);
  std::vector<float> ref_m(size_t(b.count()), INFINITY), ref_p(size_t(b.count()), INFINITY);
  Rng rng(17);
  const float min_weight = float(mc.min_weight);
  for (int step = 1; step <= 6; ++step) {
    std::vector<VoxelPrediction> fused;
    for (int k = 0; k < 3000; ++k) {
      // Voxels in [-24, 56) x [-24, 56) x [-20, 36): blocks -2 .. 3, the box is [-4, 36) x ...
      const Vec3i v(int(rng.next() % 80) - 24, int(rng.next() % 80) - 24, int(rng.next() % 56) - 20);
      TsdfVoxel& x = measured.layer().allocateVoxel(v);
      x.weight = std::max(x.weight, (rng.next() % 3 == 0) ? 0.0f : 0.5f);  // some stay unobserved
      if (k % 2 == 0) fused.push_back({v, 0.8f, 2, 1.0f});
    }
    predicted.fuse(fused);
    const float t = float(step);
    times.update(t, measured, &predicted);
    for (int64_t l = 0; l < b.count(); ++l) {
      const Vec3i v = b.fromLinear(l);
      const TsdfVoxel* m = measured.layer().voxel(v);
      if (std::isinf(ref_m[size_t(l)]) && m && m->weight >= min_weight) ref_m[size_t(l)] = t;
      const PredictedVoxel* p = predicted.layer().voxel(v);
      if (std::isinf(ref_p[size_t(l)]) && p && p->observed) ref_p[size_t(l)] = t;
    }
  }
  int stamped = 0;
  for (int64_t l = 0; l < b.count(); ++l) {
    const Vec3i v = b.fromLinear(l);
    ASSERT_EQ(times.measuredTime(v), ref_m[size_t(l)]) << v.transpose();
    ASSERT_EQ(times.predictedTime(v), ref_p[size_t(l)]) << v.transpose();
    stamped += std::isfinite(ref_m[size_t(l)]);
  }
  EXPECT_GT(stamped, 500);
  EXPECT_LT(stamped, int(b.count()));
}

TEST(ObservationTimes, PredictedVoxelsAreStampedWhenFirstFused) {
  TsdfMapConfig mc;
  mc.voxel_size_m = kVoxel;
  TsdfMap measured(mc);
  FusionConfig fc;
  PredictedMap predicted(kVoxel, fc);
  ObservationTimes times(box());
  const Vec3i occ(3, 3, 3), free_voxel(4, 3, 3);
  ASSERT_EQ(predicted.fuse({{occ, 0.9f, 3, 1.0f}, {free_voxel, 0.05f, 3, 1.0f}}), 2);
  times.update(3.0, measured, &predicted);
  EXPECT_EQ(times.predictedTime(occ), 3.0f);
  EXPECT_EQ(times.predictedTime(free_voxel), 3.0f);
  const ReplayVoxels v = collectReplayVoxels(measured, &predicted, times, 9.0);
  ASSERT_EQ(v.predicted.size(), 1u) << "only predicted-occupied voxels are drawn";
  EXPECT_EQ(v.predicted[0].voxel, occ);
  EXPECT_EQ(v.predicted[0].label, 3);
  EXPECT_GT(v.predicted[0].log_odds, 0.0f);
}

TEST(ReplayVoxelsFile, RoundTripsAndEveryTruncationOrCorruptionIsAClearError) {
  ReplayVoxels v;
  v.voxel_size_m = kVoxel;
  v.measured = {{Vec3i(1, 2, 3), 0.5f}, {Vec3i(-7, 8, 9), 12.0f}};
  v.predicted = {{Vec3i(4, 5, 6), 3.0f, 1.5f, 7}};
  const std::string bytes = serializeReplayVoxels(v);
  const ReplayVoxels back = parseReplayVoxels(bytes, "r.bin");
  EXPECT_DOUBLE_EQ(back.voxel_size_m, kVoxel);
  ASSERT_EQ(back.measured.size(), 2u);
  EXPECT_EQ(back.measured[1].voxel, Vec3i(-7, 8, 9));
  EXPECT_EQ(back.measured[1].time_s, 12.0f);
  ASSERT_EQ(back.predicted.size(), 1u);
  EXPECT_EQ(back.predicted[0].label, 7);
  EXPECT_EQ(back.predicted[0].log_odds, 1.5f);
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::string m = test::invalidArgumentMessage([&] { parseReplayVoxels(bytes.substr(0, n), "r.bin"); });
    EXPECT_EQ(m.rfind("r.bin: ", 0), 0u) << n << ": " << m;
  }
  std::string bad = bytes;
  bad[bytes.size() - 1] = char(200);  // a label that is no class
  EXPECT_NE(test::invalidArgumentMessage([&] { parseReplayVoxels(bad, "r.bin"); }).find("label"),
            std::string::npos);
  bad = bytes;
  const float nan = std::nanf("");
  std::memcpy(&bad[4 + 4 + 8 + 16 + 12], &nan, 4);  // the first measured voxel's time
  EXPECT_NE(test::invalidArgumentMessage([&] { parseReplayVoxels(bad, "r.bin"); }).find("finite"),
            std::string::npos);
  EXPECT_NE(test::invalidArgumentMessage([&] { parseReplayVoxels(bytes + "x", "r.bin"); })
                .find("do not match its size"),
            std::string::npos);
}

}  // namespace
}  // namespace foresight
