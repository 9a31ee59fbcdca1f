// Predicted map: each fusion strategy against its equation, the view definitions of thesis
// Table 3.1 on constructed map pairs, and the approaches.
#include <gtest/gtest.h>

#include <cmath>

#include "foresight/mapping/map_views.h"
#include "test_paths.h"

namespace foresight {
namespace {

constexpr double kV = 0.08;

float clampL(double l, const FusionConfig& c) {
  return float(std::clamp(l, logit(c.clamp_min_probability), logit(c.clamp_max_probability)));
}

VoxelPrediction at(const Vec3i& v, float p, uint8_t cls = uint8_t(SemanticClass::kSofa)) {
  return VoxelPrediction{v, p, cls, 1.0f};
}

// Feeds `ps` one by one into a fresh map with `strategy`; returns the voxel's log-odds after each.
std::vector<float> feed(FusionStrategyKind strategy, const std::vector<float>& ps,
                        FusionConfig c = {}) {
  c.strategy = strategy;
  PredictedMap map(kV, c);
  std::vector<float> out;
  for (float p : ps) {
    map.fuse({at(Vec3i(1, 2, 3), p)});
    out.push_back(map.logOdds(Vec3i(1, 2, 3)));
  }
  return out;
}

TEST(FusionStrategy, LogOddsAddsLogitOfTheNetworkProbabilityAndClamps) {  // eq. 3.6
  const FusionConfig c;
  const auto l = feed(FusionStrategyKind::kLogOdds, {0.8f, 0.3f, 0.99f, 0.99f, 0.01f});
  double L = 0;
  for (size_t i = 0; i < l.size(); ++i) {
    L = clampL(L + logit(double(std::vector<float>{0.8f, 0.3f, 0.99f, 0.99f, 0.01f}[i])), c);
    EXPECT_NEAR(l[i], L, 1e-5) << i;
  }
  EXPECT_NEAR(l[3], logit(0.97), 1e-6);  // clamped at the top
}

TEST(FusionStrategy, NaiveWritesOccupiedPredictionsOrUnobservedVoxelsOnly) {  // eq. 3.7
  const FusionConfig c;
  // First free prediction: unobserved → written. Second free: observed → not written.
  // Occupied: written. Free again: not written.
  const auto l = feed(FusionStrategyKind::kNaive, {0.3f, 0.2f, 0.9f, 0.1f});
  EXPECT_NEAR(l[0], logit(0.3), 1e-6);
  EXPECT_NEAR(l[1], logit(0.3), 1e-6);
  EXPECT_NEAR(l[2], clampL(logit(0.3) + logit(0.9), c), 1e-6);
  EXPECT_NEAR(l[3], l[2], 0);
}

TEST(FusionStrategy, ScFusionFusesOnlyOccupiedWithItsConstant) {  // eq. 3.8
  FusionConfig c;
  c.strategy = FusionStrategyKind::kScFusion;
  PredictedMap map(kV, c);
  map.fuse({at(Vec3i(0, 0, 0), 0.2f), at(Vec3i(1, 0, 0), 0.7f), at(Vec3i(1, 0, 0), 0.99f)});
  EXPECT_EQ(map.state(Vec3i(0, 0, 0)), VoxelState::kUnknown) << "free predictions are not fused";
  EXPECT_NEAR(map.logOdds(Vec3i(1, 0, 0)), 2 * logit(0.51), 1e-6);
  EXPECT_EQ(map.state(Vec3i(1, 0, 0)), VoxelState::kOccupied);
}

TEST(FusionStrategy, WeightedUsesTheTwoConstants) {  // eq. 3.9
  const FusionConfig c;
  const auto l = feed(FusionStrategyKind::kWeighted, {0.9f, 0.51f, 0.2f, 0.5f});
  EXPECT_NEAR(l[0], logit(0.675), 1e-6);
  EXPECT_NEAR(l[1], 2 * logit(0.675), 1e-6);
  EXPECT_NEAR(l[2], 2 * logit(0.675) + logit(0.45), 1e-6);
  EXPECT_NEAR(l[3], 2 * logit(0.675) + 2 * logit(0.45), 1e-6) << "p = 0.5 is free";
  const auto top = feed(FusionStrategyKind::kWeighted, std::vector<float>(20, 0.9f));
  EXPECT_NEAR(top.back(), logit(0.97), 1e-6);
  const auto bottom = feed(FusionStrategyKind::kWeighted, std::vector<float>(40, 0.1f));
  EXPECT_NEAR(bottom.back(), logit(0.12), 1e-6);
}

TEST(FusionStrategy, CountingAddsOnlyWhenTheMajorityFlips) {  // eq. 3.10
  const float o = float(logit(0.675)), f = float(logit(0.45));
  // Counts (occ, free) after each: (1,0) none→occ: +o; (2,0); (2,1); (2,2) tie keeps occ;
  // (2,3) occ→free: +f; (3,3) tie; (4,3) free→occ: +o.
  const auto l = feed(FusionStrategyKind::kCounting, {0.9f, 0.9f, 0.1f, 0.1f, 0.1f, 0.9f, 0.9f});
  const std::vector<float> expect = {o, o, o, o, o + f, o + f, o + f + o};
  ASSERT_EQ(l.size(), expect.size());
  for (size_t i = 0; i < expect.size(); ++i) EXPECT_NEAR(l[i], expect[i], 1e-6) << i;
  // A tie followed by the old majority is no flip: occ, free, occ → o only.
  const auto t = feed(FusionStrategyKind::kCounting, {0.9f, 0.1f, 0.9f});
  EXPECT_NEAR(t[2], o, 1e-6);
}

TEST(FusionStrategy, DecayWeightsByDistanceFromTheCamera) {
  FusionConfig c;
  c.decay_distance_m = 2.0;
  PredictedMap map(kV, c);
  VoxelPrediction p = at(Vec3i(0, 0, 0), 0.9f);
  p.distance_m = 3.0f;
  map.fuse({p});
  EXPECT_NEAR(map.logOdds(Vec3i(0, 0, 0)), std::exp(-1.5) * logit(0.675), 1e-6);
}

TEST(PredictedMap, OnlyTheGivenVoxelsAreTouchedAndClassesAreVoted) {
  PredictedMap map(kV, FusionConfig{});
  map.fuse({at(Vec3i(5, 5, 5), 0.9f, uint8_t(SemanticClass::kBed)),
            at(Vec3i(5, 5, 5), 0.8f, uint8_t(SemanticClass::kSofa)),
            at(Vec3i(5, 5, 5), 0.9f, uint8_t(SemanticClass::kSofa)),
            at(Vec3i(6, 5, 5), 0.1f)});
  EXPECT_EQ(map.observedVoxelCount(), 2u);
  EXPECT_EQ(map.label(Vec3i(5, 5, 5)), uint8_t(SemanticClass::kSofa));
  EXPECT_EQ(map.label(Vec3i(6, 5, 5)), uint8_t(SemanticClass::kEmpty));
  EXPECT_EQ(map.label(Vec3i(7, 5, 5)), kUnknownLabel);
  EXPECT_EQ(map.state(Vec3i(7, 5, 5)), VoxelState::kUnknown);
  EXPECT_EQ(map.state(Vec3i(5, 6, 5)), VoxelState::kUnknown);
}

TEST(PredictedMap, BadConstantsAreRejectedByName) {
  FusionConfig c;
  c.p_free_const = 0.6;
  EXPECT_NE(test::invalidArgumentMessage([&] { PredictedMap(kV, c); }).find("fusion.p_free_const"),
            std::string::npos);
  EXPECT_NE(test::invalidArgumentMessage([] { parseFusionStrategy("bayes", "fusion.strategy"); })
                .find("allowed: log_odds, naive, scfusion, weighted, counting"),
            std::string::npos);
}

// ---- Views (Table 3.1) on constructed pairs.

enum class M { kUnknown, kFree, kOccupied };
enum class P { kUnknown, kFreeWeak, kFreeSure, kOccWeak, kOccSure };

struct Pair {
  TsdfMap measured{TsdfMapConfig{}};
  PredictedMap predicted;
  Pair() : predicted(kV, [] {
             FusionConfig c;
             c.clamp_min_probability = 0.01;  // so free predictions can reach σ(|L|) ≥ 0.95
             return c;
           }()) {}
  void set(const Vec3i& v, M m, P p) {
    if (m != M::kUnknown) {
      TsdfVoxel& t = measured.layer().allocateVoxel(v);
      t.weight = 1.0f;
      t.distance = m == M::kFree ? 0.3f : 0.0f;
    }
    const float prob = (p == P::kFreeWeak || p == P::kFreeSure) ? 0.2f : 0.9f;
    const int n = (p == P::kFreeSure) ? 40 : (p == P::kOccSure) ? 10 : 1;
    if (p == P::kUnknown) return;
    for (int i = 0; i < n; ++i) predicted.fuse({at(v, prob)});
  }
};

VoxelState fromM(M m) {
  return m == M::kUnknown ? VoxelState::kUnknown
         : m == M::kFree  ? VoxelState::kFree
                          : VoxelState::kOccupied;
}
VoxelState fromP(P p) {
  return p == P::kUnknown                           ? VoxelState::kUnknown
         : (p == P::kFreeWeak || p == P::kFreeSure) ? VoxelState::kFree
                                                    : VoxelState::kOccupied;
}
bool sure(P p) { return p == P::kFreeSure || p == P::kOccSure; }

// The definitions of DESIGN.md §6, written out independently of MapView.
VoxelState expected(MapViewKind k, M m, P p) {
  switch (k) {
    case MapViewKind::kMeasured: return fromM(m);
    case MapViewKind::kPredicted: return fromP(p);
    case MapViewKind::kHierarchical: return m != M::kUnknown ? fromM(m) : fromP(p);
    case MapViewKind::kHierarchical2:
      return m != M::kUnknown ? fromM(m) : (sure(p) ? fromP(p) : VoxelState::kUnknown);
  }
  return VoxelState::kUnknown;
}

class ApproachViews : public ::testing::TestWithParam<std::string> {};

TEST_P(ApproachViews, EveryViewReturnsTheStateOfItsDefinition) {
  const Approach& a = approachByName(GetParam(), "approach");
  Pair pair;
  std::vector<std::tuple<Vec3i, M, P>> cases;
  int x = 0;
  for (M m : {M::kUnknown, M::kFree, M::kOccupied}) {
    for (P p : {P::kUnknown, P::kFreeWeak, P::kFreeSure, P::kOccWeak, P::kOccSure}) {
      // Spread over several blocks (16 voxels), negative indices included, so the reader's
      // block cache is exercised across block boundaries.
      const Vec3i v(7 * x - 40, 17 * (x % 3) - 20, 0);
      ++x;
      pair.set(v, m, p);
      cases.emplace_back(v, m, p);
    }
  }
  for (MapViewKind k : {a.traversability, a.information}) {
    // "Sure" and "weak" are read at a threshold of 0.95 here (Pair's clamps let free voxels
    // reach it); the default threshold is tested at the default clamps below.
    const MapView view(k, &pair.measured, &pair.predicted, 0.95);
    MapViewReader reader(view);
    for (int pass = 0; pass < 2; ++pass) {  // forwards, then backwards through the blocks
      for (size_t i = 0; i < cases.size(); ++i) {
        const auto& [v, m, p] = cases[pass == 0 ? i : cases.size() - 1 - i];
        VoxelSource src_view, src_reader;
        EXPECT_EQ(view.state(v, &src_view), expected(k, m, p))
            << a.name << " " << mapViewName(k) << " m=" << int(m) << " p=" << int(p);
        EXPECT_EQ(reader.state(v, &src_reader), expected(k, m, p)) << "reader, " << mapViewName(k);
        EXPECT_EQ(src_reader, src_view);
        // A neighbour nobody wrote: UNKNOWN in every view, through both paths.
        EXPECT_EQ(reader.state(v + Vec3i(0, 0, 1)), VoxelState::kUnknown);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Table31, ApproachViews,
                         ::testing::Values("conventional", "conservative", "conservative_plus",
                                           "cautiously_optimistic", "optimistic",
                                           "over_optimistic"));

TEST(MapView, Hierarchical2TreatsConfidentFreeAndOccupiedAlike) {
  Pair pair;
  pair.set(Vec3i(0, 0, 0), M::kUnknown, P::kFreeSure);
  pair.set(Vec3i(1, 0, 0), M::kUnknown, P::kOccSure);
  pair.set(Vec3i(2, 0, 0), M::kUnknown, P::kFreeWeak);
  pair.set(Vec3i(3, 0, 0), M::kUnknown, P::kOccWeak);
  const MapView h2(MapViewKind::kHierarchical2, &pair.measured, &pair.predicted, 0.95);
  EXPECT_EQ(h2.state(Vec3i(0, 0, 0)), VoxelState::kFree);
  EXPECT_EQ(h2.state(Vec3i(1, 0, 0)), VoxelState::kOccupied);
  EXPECT_EQ(h2.state(Vec3i(2, 0, 0)), VoxelState::kUnknown);
  EXPECT_EQ(h2.state(Vec3i(3, 0, 0)), VoxelState::kUnknown);
  EXPECT_GE(h2.confidence(Vec3i(0, 0, 0)), 0.95);
  EXPECT_GE(h2.confidence(Vec3i(1, 0, 0)), 0.95);
  EXPECT_NEAR(h2.confidence(Vec3i(2, 0, 0)), 0.5, 1e-12);
}

TEST(MapView, Hierarchical2AtTheDefaultsTrustsVoxelsFusedToEitherClamp) {
  // Default fusion (weighted, clamps [0.12, 0.97]) and the default threshold: a free voxel fused
  // to the lower clamp has σ(|L|) = 0.88, which the old threshold of 0.95 could never trust —
  // cautiously_optimistic then treated every predicted-free voxel as unknown.
  const FusionConfig c;
  TsdfMap measured{TsdfMapConfig{}};
  PredictedMap predicted(kV, c);
  const Vec3i free_v(0, 0, 0), occ_v(1, 0, 0), once_free(2, 0, 0), torn(3, 0, 0);
  for (int i = 0; i < 30; ++i) predicted.fuse({at(free_v, 0.1f), at(occ_v, 0.9f)});
  ASSERT_FLOAT_EQ(predicted.logOdds(free_v), float(logit(c.clamp_min_probability)));
  ASSERT_FLOAT_EQ(predicted.logOdds(occ_v), float(logit(c.clamp_max_probability)));
  predicted.fuse({at(once_free, 0.2f)});
  // One occupied then three free predictions: L = logit 0.675 + 3 logit 0.45 = 0.13, p = 0.53.
  predicted.fuse({at(torn, 0.9f)});
  for (int i = 0; i < 3; ++i) predicted.fuse({at(torn, 0.2f)});
  const MapView h2(MapViewKind::kHierarchical2, &measured, &predicted, c.confidence_threshold);
  EXPECT_EQ(h2.state(free_v), VoxelState::kFree);
  EXPECT_EQ(h2.state(occ_v), VoxelState::kOccupied);
  EXPECT_EQ(h2.state(once_free), VoxelState::kFree) << "one free update (p = 0.45) reaches 0.55";
  EXPECT_EQ(h2.state(torn), VoxelState::kUnknown) << "p = 0.53: not confident either way";
  EXPECT_NEAR(h2.confidence(free_v), 0.88, 1e-6);
  // A threshold that the free clamp cannot reach is refused, naming the key.
  FusionConfig bad;
  bad.confidence_threshold = 0.95;
  EXPECT_NE(test::invalidArgumentMessage([&] { bad.validate("fusion"); })
                .find("fusion.confidence_threshold"),
            std::string::npos);
}

TEST(Approach, TableHasSixRowsAndUnknownNamesAreErrors) {
  EXPECT_EQ(allApproaches().size(), 6u);
  EXPECT_FALSE(approachByName("conventional", "a").usesPrediction());
  EXPECT_TRUE(approachByName("conservative", "a").usesPrediction());
  EXPECT_EQ(approachByName("cautiously_optimistic", "a").traversability, MapViewKind::kHierarchical2);
  EXPECT_NE(test::invalidArgumentMessage([] { approachByName("reckless", "approach"); })
                .find("approach: got 'reckless', allowed: conventional, conservative"),
            std::string::npos);
}

}  // namespace
}  // namespace foresight
