// Coverage that can approach 1 (DESIGN.md §7): a scripted tour through every room of a house,
// scored with the rule that agrees with the ground truth, covers more of the explorable space
// than the planner's one-voxel rule (used for scoring before) could. Measured here (apartment 1,
// noise on, 269 s tour, 0.993 observed): 0.878 with the planner's rule, 0.900 with half a voxel
// (the floor's top lies on a voxel face, and its noisy distances straddle the half-voxel tie),
// 0.928 with 3/8 of a voxel, the default. What remains is the TSDF's band behind a surface: it
// bleeds through 12 cm interior walls and thin furniture (4.5 % of explorable space marked
// occupied at every height), so the 0.97 needs a mapping change, not a scoring one.
#include <gtest/gtest.h>

#include "foresight/mapping/map_metrics.h"
#include "foresight/mapping/map_views.h"
#include "foresight/pipeline/perception.h"
#include "foresight/scenes/house_generator.h"
#include "foresight/sim/simulator.h"
#include "foresight/studies/scripted_tour.h"

namespace foresight {
namespace {

TEST(TourCoverage, AFullTourScoredByTheGroundTruthRuleCoversMoreThanThePlannersRule) {
  ForesightConfig c;
  c.scene.generator.preset = HousePreset::kApartment;
  c.scene.seed = 1;
  c.simulator.collision_policy = CollisionPolicy::kContinue;
  const Scene scene = resolveScene(c.scene);
  const GroundTruth gt = computeGroundTruth(scene, c.ground_truth);
  const ScriptedTour tour(scene, gt, ScriptedTourConfig{});
  ASSERT_TRUE(tour.skippedRooms().empty());
  TsdfMap measured(c.mapping.mapConfig(c.ground_truth.voxel_size_m));
  Perception perception(scene, c, &measured, nullptr, {});
  Simulator sim(scene, c.simulator, scene.T_W_start);
  sim.setReference([&tour](double t) { return tour.at(t); });
  const double dt = 1.0 / c.camera.rate_hz, end = tour.duration() + 2.0;
  for (int64_t k = 0; k * dt <= end; ++k) {
    sim.advanceTo(k * dt);
    perception.step(sim.T_W_B(), k * dt, k);
  }
  EXPECT_TRUE(sim.collisions().empty());
  const MapMetrics scored = computeMapMetrics(
      MapView(MapViewKind::kMeasured, &measured, nullptr, 0.95, MeasuredRule::kScoring), gt);
  const MapMetrics planning = computeMapMetrics(measured, gt);
  RecordProperty("coverage_scoring_rule", std::to_string(scored.coverage));
  RecordProperty("coverage_planning_rule", std::to_string(planning.coverage));
  std::printf("tour %.0f s: observed %.4f, coverage %.4f (scoring rule) vs %.4f (planning rule), "
              "free precision %.4f, occupied recall %.4f\n",
              end, scored.observed_fraction, scored.coverage, planning.coverage,
              scored.precision_free, scored.recall_occupied);
  EXPECT_GE(scored.coverage, 0.92);
  EXPECT_LT(planning.coverage, scored.coverage - 0.04);
  // Scoring by the ground truth's rule must not buy coverage with wrong free space.
  EXPECT_GE(scored.precision_free, 0.99);
  // The planner's own rule is unchanged: the one-voxel band stays occupied for it.
  EXPECT_EQ(measured.occupiedDistance(), float(c.ground_truth.voxel_size_m));
}

}  // namespace
}  // namespace foresight
