// Coverage that can approach 1 (DESIGN.md §7): a scripted tour through every room of a house,
// scored with the rule that agrees with the ground truth, covers more of the explorable space
// than the planner's one-voxel rule (used for scoring before) could. Measured here (apartment 1,
// noise on, 269 s tour with one full turn per room centre at 1.3 m):
//   behind-surface limit (mapping.integrator.behind_surface_m)   none    0.32    0.24    0.16
//   observed fraction                                            0.993   0.979   0.976   0.973
//   coverage, scoring rule (3/8 voxel)                           0.928   0.942   0.950   0.957
//   coverage, planning rule (one voxel)                          0.878   0.898   0.911   0.914
//   free precision                                               0.9956  0.9945  0.9933  0.9918
//   occupied recall (observed)                                   0.973   0.964   0.956   0.944
// Without the limit the TSDF's band behind a surface (truncation / cos along a grazing ray)
// marks true free space behind 12 cm walls and thin furniture occupied (4.5 % of explorable
// space); the default 0.24 m keeps a doorway seen edge-on open (test_tsdf) and buys 2.2 points
// of coverage for 0.2 of free precision and 1.7 of occupied recall (surface voxels seen only at
// grazing incidence lose their negative updates).
// The camera has no gimbal, so from 1.3 m it misses floor and ceiling near the walls: further
// turns at each room centre (session 17, behind-surface limit 0.24 m, of 457074 explorable
// voxels; unknown / free scored occupied / occupied scored free):
//   turn heights                 tour    observed  coverage  unknown  free->occ  occ->free
//   1.3 m                        269 s   0.9753    0.9498    11278    9151       2512
//   1.3, 0.6, 2.1 m (this test)  470 s   0.9908    0.9641     4222    9101       3077
//   1.3, 0.45, 0.9, 1.8, 2.2 m   678 s   0.9925    0.9660     3421    9152       2966
//   1.3, 0.6, 2.1 m, noise off   470 s   0.9904    0.9639     4380    8292       3806
// 0.97 is not reached, and not for want of views or because of noise: 2.6 % of the explorable
// space is observed but scored wrong, all of it beside a ground-truth surface. Of the 9101 true
// free voxels scored occupied (this test's tour), 4845 hold a negative distance (the band
// behind a surface seen from the other side: thin walls and furniture) and 3473 a distance of
// 0.2-0.375 voxel (the cube next to a surface on a voxel face); of the 3077 occupied voxels
// scored free, 2304 lie 0.2-0.6 voxel from the measured surface (a surface on the cube's face,
// which the ground truth counts as passing through it). What is left is the map's rule at
// surfaces, not the tour.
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
  ScriptedTourConfig tour_config;
  tour_config.extra_turn_heights_m = {0.6, 2.1};
  const ScriptedTour tour(scene, gt, tour_config);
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
  std::printf("of %lld explorable voxels: unknown %lld, free scored occupied %lld, occupied scored "
              "free %lld\n",
              (long long)scored.explorable, (long long)scored.unknown,
              (long long)scored.fp_occupied, (long long)scored.fp_free);
  EXPECT_GE(scored.coverage, 0.96);
  EXPECT_GE(scored.observed_fraction, 0.99);
  EXPECT_LT(planning.coverage, scored.coverage - 0.03);
  // Scoring by the ground truth's rule must not buy coverage with wrong free space.
  EXPECT_GE(scored.precision_free, 0.99);
  // The planner's own rule is unchanged: the one-voxel band stays occupied for it.
  EXPECT_EQ(measured.occupiedDistance(), float(c.ground_truth.voxel_size_m));
}

}  // namespace
}  // namespace foresight
