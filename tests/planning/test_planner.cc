// Planner: trajectory limits, gain terms against their equations, traversability, and the
// decisions on analytic maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "foresight/common/random.h"
#include "foresight/mapping/tsdf_integrator.h"
#include "foresight/mapping/voxel_ray.h"
#include "foresight/planning/frontier_route.h"
#include "foresight/planning/informative_planner.h"
#include "test_paths.h"

namespace foresight {
namespace {

constexpr double kV = 0.08;

void setMeasured(TsdfMap* m, const Vec3i& lo, const Vec3i& hi, VoxelState s) {
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        TsdfVoxel& v = m->layer().allocateVoxel(Vec3i(x, y, z));
        v.weight = 1.0f;
        v.distance = s == VoxelState::kFree ? 0.3f : 0.0f;
      }
    }
  }
}

Vec3i vox(double x, double y, double z) { return voxelIndexOf(Vec3d(x, y, z), kV); }

// Voxels lo..hi (inclusive) allocated and UNKNOWN (weight 0) inside a measured map.
void setUnknown(TsdfMap* m, const Vec3i& lo, const Vec3i& hi) {
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) m->layer().allocateVoxel(Vec3i(x, y, z)).weight = 0.0f;
    }
  }
}

TEST(TrajectorySegment, StaysWithinTheVehicleLimits) {
  Rng rng(4);
  VehicleLimits lim;
  for (int k = 0; k < 200; ++k) {
    const Vec3d a(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.5, 2));
    const Vec3d b = a + Vec3d(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-1, 1)) *
                            (k % 3 == 0 ? 0.05 : 1.0);
    const TrajectorySegment s(a, rng.uniform(-M_PI, M_PI), b, rng.uniform(-M_PI, M_PI), lim);
    double vmax = 0, amax = 0, wmax = 0, dwmax = 0;
    for (int i = 0; i <= 400; ++i) {
      const double t = s.duration() * i / 400.0;
      const TrajectoryPoint p = s.at(t);
      vmax = std::max(vmax, p.velocity_W.norm());
      amax = std::max(amax, p.acceleration_W.norm());
      wmax = std::max(wmax, std::abs(p.yaw_rate_rad_s));
      dwmax = std::max(dwmax, std::abs(p.yaw_acceleration_rad_s2));
      if (i > 0 && i < 400) {  // the yaw acceleration is the yaw rate's derivative
        const double h = 1e-6 * s.duration();
        EXPECT_NEAR(p.yaw_acceleration_rad_s2,
                    (s.at(t + h).yaw_rate_rad_s - s.at(t - h).yaw_rate_rad_s) / (2 * h),
                    1e-4 * (1 + std::abs(p.yaw_acceleration_rad_s2)));
      }
    }
    EXPECT_LE(vmax, lim.max_speed_m_s * (1 + 1e-6));
    EXPECT_LE(amax, lim.max_acceleration_m_s2 * (1 + 1e-6));
    EXPECT_LE(wmax, lim.max_yaw_rate_rad_s * (1 + 1e-6));
    EXPECT_LE(dwmax, lim.max_yaw_acceleration_rad_s2 * (1 + 1e-6));
    EXPECT_TRUE(s.at(0).position_W.isApprox(a));
    EXPECT_TRUE(s.at(s.duration()).position_W.isApprox(b));
    EXPECT_LT(s.at(s.duration()).velocity_W.norm(), 1e-12) << "rest to rest";
    // The planner's time cost is the flown duration: at least the limit-bound minimum.
    EXPECT_GE(s.duration(), (b - a).norm() / lim.max_speed_m_s);
  }
}

TEST(Gain, EveryTermEqualsItsEquation) {
  TsdfMap measured{TsdfMapConfig{}};
  FusionConfig fc;
  PredictedMap predicted(kV, fc);
  // Voxel A: measured free. B: unmeasured, predicted free (L = logit 0.45). C: unmeasured,
  // predicted occupied twice (L = 2 logit 0.675 > 0.8). D: nothing at all.
  const Vec3i A(0, 0, 0), B(1, 0, 0), C(2, 0, 0), D(3, 0, 0);
  setMeasured(&measured, A, A, VoxelState::kFree);
  predicted.fuse({{B, 0.2f, 3, 1.0f}, {C, 0.9f, 3, 1.0f}, {C, 0.9f, 3, 1.0f}, {A, 0.9f, 3, 1.0f}});
  const MapView info(MapViewKind::kHierarchical, &measured, &predicted);
  const PlanningMaps maps{&measured, &predicted, &info, &info};
  GainConfig g;
  g.set = GainSet::kSsc;
  const GainTerms a = voxelGain(maps, A, g), b = voxelGain(maps, B, g), c = voxelGain(maps, C, g),
                  d = voxelGain(maps, D, g);
  EXPECT_EQ(a.unknown, 0);
  EXPECT_EQ(a.unmeasured, 0) << "measured voxels give no prediction gain";
  EXPECT_EQ(a.confidence, 0);
  EXPECT_EQ(b.unknown, 0) << "hierarchical view: predicted free is known";
  EXPECT_EQ(b.unmeasured, 1);
  EXPECT_NEAR(b.confidence, 0.8 - std::abs(logit(0.45)), 1e-6);
  EXPECT_EQ(c.unmeasured, 0);
  EXPECT_NEAR(c.confidence, std::max(0.0, 0.8 - 2 * logit(0.675)), 1e-6);
  EXPECT_EQ(d.unknown, 1);
  EXPECT_EQ(d.confidence, 0);
  // G_total (eq. 3.14) and the conventional set.
  EXPECT_NEAR(b.total(g), 0.225 * 1 + 0.2 * (0.8 - std::abs(logit(0.45))), 1e-6);
  g.set = GainSet::kConventional;
  EXPECT_EQ(b.total(g), 0.0);
  EXPECT_EQ(d.total(g), 1.0);
  // scx: a measured voxel scores nothing; unmeasured ones by their predicted state, optionally
  // weighted by 2|p − ½|; wholly unknown ones by the unknown weight.
  g.set = GainSet::kScx;
  g.scx.predicted_occupied_weight = 0.7;
  g.scx.predicted_free_weight = 0.3;
  g.scx.unknown_weight = 0.1;
  EXPECT_EQ(a.total(g), 0.0);
  EXPECT_EQ(b.predicted_free, 1);
  EXPECT_EQ(b.predicted_occupied, 0);
  EXPECT_EQ(c.predicted_occupied, 1);
  EXPECT_EQ(d.unpredicted, 1);
  EXPECT_NEAR(b.total(g), 0.3, 1e-12);
  EXPECT_NEAR(c.total(g), 0.7, 1e-12);
  EXPECT_NEAR(d.total(g), 0.1, 1e-12);
  EXPECT_NEAR(c.completionPart(g), 0.7, 1e-12);
  EXPECT_EQ(d.completionPart(g), 0.0);
  g.scx.confidence_weighting = true;
  EXPECT_NEAR(voxelGain(maps, B, g).predicted_free, 2 * std::abs(0.45 - 0.5), 1e-6);
  EXPECT_NEAR(voxelGain(maps, C, g).predicted_occupied,
              2 * std::abs(sigmoid(2 * logit(0.675)) - 0.5), 1e-6);
  EXPECT_EQ(voxelGain(maps, D, g).unpredicted, 1) << "no prediction: no confidence to weight by";
  // The conventional count: not measured.
  EXPECT_EQ(a.conventional, 0);
  EXPECT_EQ(b.conventional + c.conventional + d.conventional, 3);
}

TEST(Gain, VisibleVoxelsAreCountedOnce) {
  // All unknown, no obstacles: every voxel the rays reach is unknown; the gain over all yaws
  // (bins) must equal the number of distinct voxels the same rays cross.
  TsdfMap measured{TsdfMapConfig{}};
  const MapView view(MapViewKind::kMeasured, &measured, nullptr);
  const PlanningMaps maps{&measured, nullptr, &view, &view};
  GainConfig g;
  const CameraIntrinsics K = CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2);
  const Vec3d c(0.33, 0.17, 1.21);
  const ViewpointGain vg(maps, c, K, g);
  std::unordered_set<Vec3i, BlockIndexHash> distinct;
  const double half_vfov = std::atan(240.0 / K.fy);
  const int bins = 36;
  for (int b = 0; b < bins; ++b) {
    for (int e = 0; e < g.elevation_rays; ++e) {
      const double az = (b + 0.5) * 2 * M_PI / bins;
      const double el = -half_vfov + (e + 0.5) * (2 * half_vfov / g.elevation_rays);
      const Vec3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      traverseCells(c, c + dir * g.max_range_m, kV, [&](const Vec3i& v) {
        distinct.insert(v);
        return true;
      });
    }
  }
  double total = 0;
  for (int q = 0; q < 4; ++q) total += vg.at(M_PI / 4 + q * M_PI / 2).unknown;  // 4 × 90° = all
  EXPECT_EQ(total, double(distinct.size()));
  EXPECT_EQ(vg.voxelsSeen(), int(distinct.size()));
}

TEST(Traversability, FullSphereWithClearingRadius) {
  TsdfMap measured{TsdfMapConfig{}};
  setMeasured(&measured, vox(-2, -2, 0), vox(2, 2, 2), VoxelState::kFree);
  setMeasured(&measured, vox(1.0, 0, 1.0), vox(1.0, 0, 1.0), VoxelState::kOccupied);
  const MapView view(MapViewKind::kMeasured, &measured, nullptr);
  TraversabilityConfig t;  // 0.25 m
  const Vec3d far(-1.5, -1.5, 1.0);
  // The occupied voxel's cube is [0.96, 1.04) x [0, 0.08) x [0.96, 1.04).
  EXPECT_FALSE(pointTraversable(view, Vec3d(1.0, 0.04, 1.0), far, t));
  EXPECT_FALSE(pointTraversable(view, Vec3d(0.72, 0.04, 1.0), far, t)) << "0.24 m from the face";
  EXPECT_TRUE(pointTraversable(view, Vec3d(0.70, 0.04, 1.0), far, t)) << "0.26 m away";
  // Diagonal from the cube's corner (0.96, 0, 0.96): 0.2 m along x and z is 0.283 m away.
  EXPECT_TRUE(pointTraversable(view, Vec3d(0.76, 0.04, 0.76), far, t));
  EXPECT_FALSE(pointTraversable(view, Vec3d(0.80, 0.04, 0.80), far, t)) << "0.226 m away";
  // Unknown space: blocked, unless within the clearing radius of the vehicle.
  const Vec3d outside(2.3, 2.3, 1.0);
  EXPECT_FALSE(pointTraversable(view, outside, far, t));
  TsdfMap empty{TsdfMapConfig{}};
  const MapView blank(MapViewKind::kMeasured, &empty, nullptr);
  // 0.15 m from the vehicle (the full 0.25 m checked): voxel centres within 0.47 m of it.
  const Vec3d p(0, 0, 1), vehicle(0.15, 0, 1);
  t.clearing_radius_m = 0.5;
  EXPECT_TRUE(pointTraversable(blank, p, vehicle, t));
  t.clearing_radius_m = 0.2;
  EXPECT_FALSE(pointTraversable(blank, p, vehicle, t));
}

TEST(Traversability, TheMarginRampsInFromTheVehicle) {
  // A wall whose face is the plane x = 0.96; the vehicle stands 0.2 m from it, inside its
  // 0.25 m check radius but outside its 0.1 m collision radius (a wall measured after arrival).
  TsdfMap measured{TsdfMapConfig{}};
  setMeasured(&measured, vox(-2, -2, 0), vox(2, 2, 2), VoxelState::kFree);
  setMeasured(&measured, vox(1.0, -2, 0), vox(1.2, 2, 2), VoxelState::kOccupied);
  const MapView view(MapViewKind::kMeasured, &measured, nullptr);
  TraversabilityConfig t;
  const Vec3d at(0.76, 0.04, 1.0);
  EXPECT_TRUE(pointTraversable(view, at, at, t)) << "only the collision radius at the vehicle";
  EXPECT_FALSE(pointTraversable(view, at, Vec3d(-1, 0.04, 1.0), t)) << "full margin elsewhere";
  // Moving straight away is open all the way; along the wall the margin closes in after 0.1 m.
  EXPECT_EQ(traversableFraction(view, at, at - Vec3d(1.5, 0, 0), at, t), 1.0);
  EXPECT_TRUE(pointTraversable(view, at + Vec3d(0, 0.08, 0), at, t));
  EXPECT_FALSE(pointTraversable(view, at + Vec3d(0, 0.12, 0), at, t));
  // Never nearer than the collision radius, however close to the vehicle.
  EXPECT_FALSE(pointTraversable(view, Vec3d(0.88, 0.04, 1.0), Vec3d(0.84, 0.04, 1.0), t));
  EXPECT_TRUE(pointTraversable(view, Vec3d(0.84, 0.04, 1.0), Vec3d(0.84, 0.04, 1.0), t));
}

TEST(Traversability, AStartToleranceLetsAVehicleLeaveAnOccupiedCubeInsideItsRadius) {
  // SC-Explorer's regime (0.35 m vehicle, 0.05 m margin) as traced on large_flat 102 seed 2:
  // the band voxel in front of a bed top at 0.52 m is OCCUPIED (its centre 0.078 m in front of
  // the surface), and its cube [0.56, 0.64) comes within 0.348 m of the vehicle hovering at
  // 0.988 m, though the bed top is 0.47 m below it. With no tolerance nothing can leave.
  TsdfMap measured{TsdfMapConfig{}};
  setMeasured(&measured, vox(-2, -2, 0), vox(2, 2, 2.5), VoxelState::kFree);
  setMeasured(&measured, vox(-2, -2, 0.6), vox(2, 2, 0.6), VoxelState::kOccupied);
  const MapView view(MapViewKind::kMeasured, &measured, nullptr);
  TraversabilityConfig t;
  t.vehicle_radius_m = 0.35;
  t.safety_margin_m = 0.05;
  const Vec3d at(0.04, 0.04, 0.64 + 0.348);
  const Vec3d up(0, 0, 1), side(1, 0, 0), down(0, 0, -1);
  EXPECT_FALSE(pointTraversable(view, at, at, t));
  for (const Vec3d& d : {up, side, down}) {
    EXPECT_EQ(traversableFraction(view, at, at + d, at, t), 0.0) << d.transpose();
  }
  t.start_tolerance_m = 0.08;
  EXPECT_NO_THROW(t.validate("planner.traversability"));
  EXPECT_TRUE(pointTraversable(view, at, at, t));
  // Straight away from the cube: open. Along it: closed within the tolerance's 0.08 m. Toward
  // it: closed at the first step.
  EXPECT_EQ(traversableFraction(view, at, at + up, at, t), 1.0);
  const double along = traversableFraction(view, at, at + side, at, t);
  EXPECT_GT(along, 0.0);
  EXPECT_LE(along, 0.08);
  EXPECT_EQ(traversableFraction(view, at, at + down, at, t), 0.0);
  // Nearer than the radius less the tolerance is still refused at the vehicle itself.
  const Vec3d closer(0.04, 0.04, 0.64 + 0.26);
  EXPECT_FALSE(pointTraversable(view, closer, closer, t));
  // The tolerance must leave a sphere at the vehicle.
  t.start_tolerance_m = 0.34;
  EXPECT_THROW(t.validate("planner.traversability"), std::invalid_argument);
}

// A known free hall 10 x 10 x 2.4 m with walls; one side beyond the hall is unknown.
struct Hall {
  TsdfMap measured{TsdfMapConfig{}};
  explicit Hall(const Vec3d& unknown_dir) {
    setMeasured(&measured, vox(-5, -5, -0.1), vox(5, 5, 2.5), VoxelState::kFree);
    setMeasured(&measured, vox(-5, -5, -0.2), vox(5, 5, -0.1), VoxelState::kOccupied);
    // Closed by measured walls: beyond an open side the unknown outside the hall would be a
    // gain 5 m away in every direction, and which one wins would hang on the turn's time.
    setMeasured(&measured, vox(-5.2, -5.2, -0.1), vox(-5.1, 5.2, 2.5), VoxelState::kOccupied);
    setMeasured(&measured, vox(5.1, -5.2, -0.1), vox(5.2, 5.2, 2.5), VoxelState::kOccupied);
    setMeasured(&measured, vox(-5.2, -5.2, -0.1), vox(5.2, -5.1, 2.5), VoxelState::kOccupied);
    setMeasured(&measured, vox(-5.2, 5.1, -0.1), vox(5.2, 5.2, 2.5), VoxelState::kOccupied);
    // Remove knowledge from a slab in the unknown direction (2.5 .. 5 m away).
    for (double s = 2.5; s <= 5.0; s += kV) {
      for (double l = -5; l <= 5; l += kV) {
        for (double z = 0; z <= 2.5; z += kV) {
          const Vec3d lateral(-unknown_dir.y(), unknown_dir.x(), 0);
          const Vec3i v = voxelIndexOf(unknown_dir * s + lateral * l + Vec3d(0, 0, z), kV);
          if (TsdfVoxel* t = const_cast<TsdfVoxel*>(measured.layer().voxel(v))) t->weight = 0;
        }
      }
    }
  }
};

TEST(InformativePlanner, HeadsForTheLargerGainPerTime) {
  for (const Vec3d& dir : {Vec3d(1, 0, 0), Vec3d(0, -1, 0), Vec3d(-1, 0, 0)}) {
    Hall hall(dir);
    const MapView view(MapViewKind::kMeasured, &hall.measured, nullptr);
    const PlanningMaps maps{&hall.measured, nullptr, &view, &view};
    PlannerConfig cfg;
    InformativePlanner planner(cfg, CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2), 1);
    const PlannerDecision d = planner.plan(Vec3d(0, 0, 1.2), M_PI / 2 + 0.3, maps);
    ASSERT_EQ(d.kind, PlannerDecision::Kind::kExplore);
    const double yaw_err = std::remainder(d.segment.endYaw() - std::atan2(dir.y(), dir.x()), 2 * M_PI);
    EXPECT_LT(std::abs(yaw_err), M_PI / 4) << dir.transpose();
    EXPECT_GT(d.gain.unknown, 0);
  }
}

TEST(InformativePlanner, ExecutedSegmentsKeepTheVehicleRadiusFromObstacles) {
  // The hall with random pillars, everything known: plan 15 decisions, flying each segment.
  Hall hall(Vec3d(1, 0, 0));
  Rng rng(9);
  std::vector<Vec3i> occupied;
  for (int k = 0; k < 25; ++k) {
    const Vec3d c(rng.uniform(-4, 4), rng.uniform(-4, 4), 0);
    if (c.norm() < 0.8) continue;
    setMeasured(&hall.measured, vox(c.x(), c.y(), 0), vox(c.x() + 0.3, c.y() + 0.3, 2.4),
                VoxelState::kOccupied);
    for (int z = vox(0, 0, 0).z(); z <= vox(0, 0, 2.4).z(); ++z) {
      for (int y = vox(0, c.y(), 0).y(); y <= vox(0, c.y() + 0.3, 0).y(); ++y) {
        for (int x = vox(c.x(), 0, 0).x(); x <= vox(c.x() + 0.3, 0, 0).x(); ++x) {
          occupied.emplace_back(x, y, z);
        }
      }
    }
  }
  const MapView view(MapViewKind::kMeasured, &hall.measured, nullptr);
  const PlanningMaps maps{&hall.measured, nullptr, &view, &view};
  PlannerConfig cfg;
  InformativePlanner planner(cfg, CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2), 3);
  Vec3d p(0, 0, 1.2);
  double yaw = 0;
  int flown = 0;
  for (int k = 0; k < 15; ++k) {
    const PlannerDecision d = planner.plan(p, yaw, maps);
    for (int i = 0; i <= 200; ++i) {
      const Vec3d q = d.segment.at(d.segment.duration() * i / 200.0).position_W;
      for (const Vec3i& o : occupied) {
        const Vec3d lo = o.cast<double>() * kV, hi = lo + Vec3d::Constant(kV);
        const double dist = (lo - q).cwiseMax(q - hi).cwiseMax(Vec3d::Zero()).norm();
        ASSERT_GE(dist, cfg.traversability.vehicle_radius_m) << "decision " << k;
      }
    }
    flown += d.kind == PlannerDecision::Kind::kExplore;
    p = d.segment.end();
    yaw = d.segment.endYaw();
  }
  EXPECT_GT(flown, 3);
}

TEST(InformativePlanner, LeavesASpotFoundInsideItsMargin) {
  // The hall, a wall measured 0.2 m from where the vehicle stands (inside the 0.25 m check
  // radius): the planner must still fly away from it, not turn in place and give up.
  Hall hall(Vec3d(-1, 0, 0));
  setMeasured(&hall.measured, vox(1.0, -5, 0), vox(1.2, 5, 2.4), VoxelState::kOccupied);
  const MapView view(MapViewKind::kMeasured, &hall.measured, nullptr);
  const PlanningMaps maps{&hall.measured, nullptr, &view, &view};
  InformativePlanner planner(PlannerConfig{}, CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2), 2);
  const Vec3d at(0.76, 0.04, 1.2);
  const PlannerDecision d = planner.plan(at, 0, maps);
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kExplore);
  EXPECT_LT(d.segment.end().x(), at.x() - 0.4) << "away from the wall";
}

// Everything within reach known: free inside 22 x 22 x 2.4 m, closed by floor, ceiling and walls.
void knownRoom(TsdfMap* m) {
  setMeasured(m, vox(-11, -11, -0.05), vox(11, 11, 2.35), VoxelState::kFree);
  setMeasured(m, vox(-11.1, -11.1, -0.2), vox(11.1, 11.1, -0.1), VoxelState::kOccupied);
  setMeasured(m, vox(-11.1, -11.1, 2.4), vox(11.1, 11.1, 2.5), VoxelState::kOccupied);
  for (double s : {-11.1, 11.1}) {
    setMeasured(m, vox(s, -11.1, -0.2), vox(s, 11.1, 2.5), VoxelState::kOccupied);
    setMeasured(m, vox(-11.1, s, -0.2), vox(11.1, s, 2.5), VoxelState::kOccupied);
  }
}

// The planner after one explore segment A -> B in the hall (unknown beyond x = 2.5 m), and a
// second map for what comes after: everything in reach known (knownRoom), which a test edits.
struct FlownOnce {
  Hall hall{Vec3d(1, 0, 0)};
  MapView view{MapViewKind::kMeasured, &hall.measured, nullptr};
  TsdfMap known{TsdfMapConfig{}};
  MapView known_view{MapViewKind::kMeasured, &known, nullptr};
  InformativePlanner planner;
  const Vec3d A{0, 0, 1.2};
  PlannerDecision first;
  explicit FlownOnce(uint64_t seed = 7)
      : planner(PlannerConfig{}, CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2), seed) {
    first = planner.plan(A, 0, hallMaps());
    knownRoom(&known);
  }
  PlanningMaps hallMaps() const { return {&hall.measured, nullptr, &view, &view}; }
  PlanningMaps knownMaps() const { return {&known, nullptr, &known_view, &known_view}; }
  Vec3d B() const { return first.segment.end(); }
  /// Plans `n` times from `at` on the known map, each decision starting at the last one's yaw.
  PlannerDecision planRepeatedly(const Vec3d& at, double yaw, int n) {
    PlannerDecision d;
    for (int k = 0; k < n; ++k) {
      d = planner.plan(at, yaw, knownMaps());
      yaw = d.segment.endYaw();
    }
    return d;
  }
};

TEST(InformativePlanner, BacktracksAlongTheFlownPathWhereTheFullCheckNoLongerPasses) {
  // 1. Explore one segment A -> B.
  FlownOnce f;
  ASSERT_EQ(f.first.kind, PlannerDecision::Kind::kExplore);
  const Vec3d A = f.A, B = f.B();
  // 2. Now everything in reach is known (nothing to gain), and a surface measured since sits
  //    0.15-0.2 m beside the flown leg's middle: inside the 0.25 m check, outside the 0.1 m body.
  const Vec3d mid = 0.5 * (A + B), side = Vec3d(-(B - A).y(), (B - A).x(), 0).normalized();
  const Vec3i wall = voxelIndexOf(mid + 0.22 * side, kV);
  setMeasured(&f.known, wall, wall, VoxelState::kOccupied);
  const Vec3d lo = wall.cast<double>() * kV, hi = lo + Vec3d::Constant(kV);
  const double gap = [&] {  // the voxel's distance from the leg, sampled finely
    double g = 1e9;
    for (int i = 0; i <= 1000; ++i) {
      const Vec3d q = A + (B - A) * (i / 1000.0);
      g = std::min(g, (lo - q).cwiseMax(q - hi).cwiseMax(Vec3d::Zero()).norm());
    }
    return g;
  }();
  ASSERT_GT(gap, 0.1);
  ASSERT_LT(gap, 0.25);
  ASSERT_LT(traversableFraction(f.known_view, B, A, B, TraversabilityConfig{}), 1.0)
      << "the full check fails";
  // 3. Nothing worth flying at B: the quarter turns (turns_before_route), then back to A along
  //    the flown leg. (The subtree kept from step 1 is valued on these maps; with its gains from
  //    step 1 the first decision here flew on into space already known.)
  double yaw = f.first.segment.endYaw();
  const int turns = PlannerConfig{}.turns_before_route;
  ASSERT_GE(turns, 1);
  for (int k = 0; k < turns; ++k) {
    const PlannerDecision d = f.planner.plan(B, yaw, f.knownMaps());
    ASSERT_EQ(d.kind, PlannerDecision::Kind::kRotate) << k << ", gain " << d.gain.unknown;
    yaw = d.segment.endYaw();
  }
  const PlannerDecision back = f.planner.plan(B, yaw, f.knownMaps());
  ASSERT_EQ(back.kind, PlannerDecision::Kind::kBacktrack);
  EXPECT_TRUE(back.segment.end().isApprox(A));
  // The history is spent: at A, after the turns once more, there is nothing left to do.
  EXPECT_EQ(f.planRepeatedly(A, back.segment.endYaw(), 5).kind, PlannerDecision::Kind::kDone);
}

TEST(InformativePlanner, DoesNotBacktrackThroughAnObstacleOnTheFlownLeg) {
  // As above, but the surface measured since is on the leg itself (within the body radius).
  FlownOnce f;
  ASSERT_EQ(f.first.kind, PlannerDecision::Kind::kExplore);
  const Vec3i block = voxelIndexOf(0.5 * (f.A + f.B()), kV);
  setMeasured(&f.known, block, block, VoxelState::kOccupied);
  EXPECT_EQ(f.planRepeatedly(f.B(), f.first.segment.endYaw(), 5).kind, PlannerDecision::Kind::kDone);
}

// Distance from p to the segment a-b.
double segmentDistance(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + t * (b - a) - p).norm();
}

void shortcutPastABlockedLeg(uint64_t seed);

TEST(InformativePlanner, AShortcutPastABlockedLegGetsTheFullCheck) {
  // Two explore segments A -> B -> C; then the leg C -> B is blocked (an obstacle on it) and the
  // straight line C -> A, which nobody flew, crosses unknown space: no backtrack at all.
  // The geometry needs C well away from A: the first planner seed whose two decisions give it.
  for (uint64_t seed = 7;; ++seed) {
    ASSERT_LT(seed, 40u) << "no seed gives two explore segments that leave room for the case";
    FlownOnce probe(seed);
    if (probe.first.kind != PlannerDecision::Kind::kExplore) continue;
    const PlannerDecision next = probe.planner.plan(probe.B(), probe.first.segment.endYaw(),
                                                    probe.hallMaps());
    if (next.kind != PlannerDecision::Kind::kExplore) continue;
    const Vec3d B = probe.B(), C = next.segment.end();
    const Vec3d block = (voxelIndexOf(B + 0.3 * (C - B), kV).cast<double>() + Vec3d::Constant(0.5)) * kV;
    if ((C - probe.A).norm() > 2.4 && segmentDistance(block, C, probe.A) > 0.35) {
      shortcutPastABlockedLeg(seed);
      return;
    }
  }
}

void shortcutPastABlockedLeg(uint64_t seed) {
  FlownOnce f(seed);
  ASSERT_EQ(f.first.kind, PlannerDecision::Kind::kExplore);
  const Vec3d A = f.A, B = f.B();
  const PlannerDecision bc = f.planner.plan(B, f.first.segment.endYaw(), f.hallMaps());
  ASSERT_EQ(bc.kind, PlannerDecision::Kind::kExplore);
  const Vec3d C = bc.segment.end();
  const Vec3i block = voxelIndexOf(B + 0.3 * (C - B), kV);
  setMeasured(&f.known, block, block, VoxelState::kOccupied);
  const Vec3d block_centre = (block.cast<double>() + Vec3d::Constant(0.5)) * kV;
  ASSERT_GT(segmentDistance(block_centre, C, A), 0.35) << "only the unknown gap blocks the shortcut";
  const Vec3d gap = 0.5 * (C + A);  // unknown, more than the clearing radius from C
  ASSERT_GT((gap - C).norm(), 1.2);
  const_cast<TsdfVoxel*>(f.known.layer().voxel(voxelIndexOf(gap, kV)))->weight = 0;
  const PlannerDecision d = f.planRepeatedly(C, bc.segment.endYaw(), 5);
  EXPECT_EQ(d.kind, PlannerDecision::Kind::kDone) << "ended at " << d.segment.end().transpose();
}

// A known room with a long known corridor whose far end opens onto unknown space 12 m away:
// nothing is worth flying within the local sampling box (±5 m), so the planner turns in place;
// sampling globally while it turns, its tree reaches the corridor's end and it flies there.
// Without global sampling it turns, finds nothing and has nowhere to go.
TEST(InformativePlanner, SamplesTheExploredVolumeWhenNothingNearbyIsWorthFlying) {
  TsdfMap m{TsdfMapConfig{}};
  // Solid all round, then the room and corridor carved out as known free space.
  setMeasured(&m, vox(-3.3, -1.8, -0.2), vox(12, 1.8, 2.6), VoxelState::kOccupied);
  setMeasured(&m, vox(-3, -1.5, 0.0), vox(12, 1.5, 2.3), VoxelState::kFree);
  const MapView view(MapViewKind::kMeasured, &m, nullptr);
  const PlanningMaps maps{&m, nullptr, &view, &view};
  const auto K = CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2);
  auto run = [&](bool global) {
    PlannerConfig c;
    c.global_sampling = global;
    InformativePlanner planner(c, K, 3);
    double yaw = 0;
    for (int k = 0; k < 6; ++k) {
      const PlannerDecision d = planner.plan(Vec3d(0, 0, 1.2), yaw, maps);
      if (d.kind != PlannerDecision::Kind::kRotate) return d;
      yaw = d.segment.endYaw();
    }
    return PlannerDecision{};
  };
  const PlannerDecision with = run(true);
  EXPECT_EQ(with.kind, PlannerDecision::Kind::kExplore);
  EXPECT_GT(with.segment.end().x(), 1.0) << "down the corridor, towards the unknown";
  const PlannerDecision without = run(false);
  EXPECT_NE(without.kind, PlannerDecision::Kind::kExplore);
}

// A closed room of known free space with an unknown pocket 1 m deep at its east end; a stop
// value (min_value) above anything the pocket is worth, no frontier routing. With crumb_value
// the planner turns four times, then flies towards the pocket; without, it has nothing to do
// (the stall_tuning run's failure: min_value 100 on large_flat 102 turned and backtracked in
// place for 610 s).
TEST(InformativePlanner, WithNoRouteACrumbWorthTheCrumbValueIsFlownBeforeGivingUp) {
  TsdfMap m{TsdfMapConfig{}};
  setMeasured(&m, vox(-3.3, -1.8, -0.2), vox(4.3, 1.8, 2.6), VoxelState::kOccupied);
  setMeasured(&m, vox(-3, -1.5, 0.0), vox(4.0, 1.5, 2.3), VoxelState::kFree);
  setUnknown(&m, vox(3.0, -1.5, 0.0), vox(4.0, 1.5, 2.3));
  const MapView view(MapViewKind::kMeasured, &m, nullptr);
  const PlanningMaps maps{&m, nullptr, &view, &view};
  const auto K = CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2);
  auto run = [&](double crumb, std::vector<PlannerDecision::Kind>* kinds) {
    PlannerConfig c;
    c.min_value = 1e9;
    c.crumb_value = crumb;
    c.frontier_routing = false;
    InformativePlanner planner(c, K, 3);
    double yaw = M_PI;  // facing away from the pocket
    for (int k = 0; k <= c.turns_before_route; ++k) {
      const PlannerDecision d = planner.plan(Vec3d(0, 0, 1.2), yaw, maps);
      kinds->push_back(d.kind);
      if (d.kind != PlannerDecision::Kind::kRotate) return d;
      yaw = d.segment.endYaw();
    }
    return PlannerDecision{};
  };
  std::vector<PlannerDecision::Kind> with_kinds, without_kinds;
  const PlannerDecision with = run(1.0, &with_kinds);
  // The quarter turns first (turns_before_route, facing away from the pocket), then the crumb.
  const size_t turns = size_t(PlannerConfig{}.turns_before_route);
  ASSERT_EQ(with_kinds.size(), turns + 1);
  for (size_t k = 0; k < turns; ++k) EXPECT_EQ(with_kinds[k], PlannerDecision::Kind::kRotate);
  EXPECT_EQ(with.kind, PlannerDecision::Kind::kExplore);
  EXPECT_GE(with.value, 1.0);
  EXPECT_LT(with.value, 1e9);
  EXPECT_GT(with.segment.end().x(), 0.5) << "towards the pocket";
  const PlannerDecision without = run(-1.0, &without_kinds);
  ASSERT_EQ(without_kinds.size(), turns + 1);
  EXPECT_EQ(without.kind, PlannerDecision::Kind::kDone) << "the default: nothing below min_value";
  // Refused: a crumb value above the stop value.
  PlannerConfig bad;
  bad.min_value = 10.0;
  bad.crumb_value = 20.0;
  EXPECT_NE(test::invalidArgumentMessage([&] { bad.validate("planner"); })
                .find("planner.crumb_value"),
            std::string::npos);
}

// A measured room 3.84 m square (interior voxels x, y ∈ [−24, 23], z ∈ [0, 29]) closed by
// walls, with a doorway east (10 × 25 voxels) onto a room that only the predicted map knows
// (free inside, walls predicted occupied, a predicted-occupied partition at x = 42), and a
// larger window west (16 × 30) onto space nobody knows.
struct DoorwayScene {
  TsdfMap measured{TsdfMapConfig{}};
  PredictedMap predicted{kV, FusionConfig{}};
  const Vec3d camera = Vec3d(0.04, 0.04, 1.24);
  /// `wall_p` / `room_p`: the predicted occupancy of the shell and partition / of the room.
  explicit DoorwayScene(bool partition = true, bool behind_partition = true, float wall_p = 0.9f,
                        float room_p = 0.2f) {
    setMeasured(&measured, Vec3i(-24, -24, 0), Vec3i(23, 23, 29), VoxelState::kFree);
    auto wall = [&](const Vec3i& lo, const Vec3i& hi, const Vec3i& gap_lo, const Vec3i& gap_hi) {
      for (int z = lo.z(); z <= hi.z(); ++z) {
        for (int y = lo.y(); y <= hi.y(); ++y) {
          for (int x = lo.x(); x <= hi.x(); ++x) {
            const Vec3i v(x, y, z);
            if ((v.array() >= gap_lo.array()).all() && (v.array() <= gap_hi.array()).all()) continue;
            setMeasured(&measured, v, v, VoxelState::kOccupied);
          }
        }
      }
    };
    const Vec3i none(1, 1, 1), no(0, 0, 0);
    wall(Vec3i(24, -25, -1), Vec3i(24, 24, 30), Vec3i(24, -5, 0), Vec3i(24, 4, 24));     // east
    wall(Vec3i(-25, -25, -1), Vec3i(-25, 24, 30), Vec3i(-25, -8, 0), Vec3i(-25, 7, 29));  // west
    wall(Vec3i(-25, -25, -1), Vec3i(24, -25, 30), none, no);                              // south
    wall(Vec3i(-25, 24, -1), Vec3i(24, 24, 30), none, no);                                // north
    wall(Vec3i(-25, -25, -1), Vec3i(24, 24, -1), none, no);                               // floor
    wall(Vec3i(-25, -25, 30), Vec3i(24, 24, 30), none, no);                               // ceiling
    std::vector<VoxelPrediction> in;
    for (int z = -1; z <= 30; ++z) {
      for (int y = -26; y <= 25; ++y) {
        for (int x = 25; x <= 63; ++x) {
          const bool shell = x == 63 || y == -26 || y == 25 || z == -1 || z == 30;
          const bool wall_here = shell || (partition && x == 42);
          if (!behind_partition && x > 42 && !shell) continue;
          in.push_back({Vec3i(x, y, z), wall_here ? wall_p : room_p, 3, 1.0f});
        }
      }
    }
    predicted.fuse(in);
  }
};

const CameraIntrinsics kK = CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2);

TEST(Gain, ScxPrefersLookingIntoAPredictedRoomWhereTheThesisGainLooksAtUnknownSpace) {
  const DoorwayScene scene;
  const MapView measured(MapViewKind::kMeasured, &scene.measured, nullptr);
  const MapView info(MapViewKind::kHierarchical, &scene.measured, &scene.predicted);  // conservative
  const PlanningMaps maps{&scene.measured, &scene.predicted, &measured, &info};
  GainConfig thesis;
  thesis.set = GainSet::kSsc;
  GainConfig scx;
  scx.set = GainSet::kScx;
  GainTerms best;
  const double thesis_yaw = ViewpointGain(maps, scene.camera, kK, thesis).bestYaw(16, &best);
  EXPECT_GT(best.unknown, 0);
  const ViewpointGain scx_gain(maps, scene.camera, kK, scx);
  const double scx_yaw = scx_gain.bestYaw(16, &best);
  EXPECT_LT(std::abs(std::remainder(scx_yaw - 0.0, 2 * M_PI)), M_PI / 4) << "scx looks east";
  EXPECT_LT(std::abs(std::remainder(thesis_yaw - M_PI, 2 * M_PI)), M_PI / 4)
      << "the thesis gain looks west: predicted space only marks the room down";
  EXPECT_GT(best.predicted_free, 0);
  EXPECT_EQ(best.completionPart(scx), best.total(scx)) << "unknown weight 0: all from predictions";
  // The conventional count prefers the larger window, the same as the thesis gain here.
  EXPECT_GT(scx_gain.at(M_PI).conventional, scx_gain.at(0).conventional);
}

TEST(Gain, ScxWithEveryWeightOneAndMeasuredOcclusionIsTheConventionalGain) {
  // Every visible unmeasured voxel worth 1, predicted or not, rays stopped by the measured map
  // only: the conventional planner's count on the measured map, whatever the prediction says.
  // (The headline ablation `scx_unknown_1` flew conservative + scx exactly on the conventional
  // trajectory, 6 of 6.)
  const DoorwayScene scene;
  const MapView measured(MapViewKind::kMeasured, &scene.measured, nullptr);
  const MapView info(MapViewKind::kHierarchical, &scene.measured, &scene.predicted);
  const PlanningMaps conventional_maps{&scene.measured, nullptr, &measured, &measured};
  const PlanningMaps maps{&scene.measured, &scene.predicted, &measured, &info};  // conservative
  GainConfig conventional;
  conventional.set = GainSet::kConventional;
  GainConfig scx;
  scx.set = GainSet::kScx;
  scx.scx.unknown_weight = 1.0;
  ASSERT_EQ(scx.scx.predicted_free_weight, 1.0);
  ASSERT_EQ(scx.scx.predicted_occupied_weight, 1.0);
  ASSERT_EQ(scx.scx.occlusion, GainOcclusion::kMeasured);
  const ViewpointGain a(conventional_maps, scene.camera, kK, conventional),
      b(maps, scene.camera, kK, scx);
  for (int k = 0; k < 16; ++k) {
    const double yaw = k * M_PI / 8;
    EXPECT_EQ(a.at(yaw).total(conventional), b.at(yaw).total(scx)) << yaw;
  }
  EXPECT_GT(a.at(0.0).total(conventional), 100) << "the doorway east";
  EXPECT_GT(a.at(M_PI).total(conventional), 100) << "the window west";
  // With the default unknown weight 0 the unknown west window is worth nothing to scx.
  scx.scx.unknown_weight = 0.0;
  const ViewpointGain c(maps, scene.camera, kK, scx);
  EXPECT_LT(c.at(M_PI).total(scx), 0.1 * a.at(M_PI).total(conventional));
}

TEST(Gain, ScxAtItsDefaultsSeesWherePredictionsLieNotWhatTheySay) {
  // SC-Explorer's weights (predicted occupied 1, predicted free 1, unknown 0), no confidence
  // weighting and rays stopped by the measured map: a voxel's worth is whether a volume was fused
  // over it, not what the network said there. Another network over the same voxels (walls and
  // room swapped, other confidences) scores every viewpoint the same. (The headline ablation
  // `unet2d_v1_1hz` flew conservative + scx on the headline's trajectory exactly, 6 of 6 pairs,
  // with another training of the network.)
  const DoorwayScene scene, swapped(true, true, 0.3f, 0.7f);  // walls free, room occupied
  const PredictedMap& other = swapped.predicted;
  ASSERT_EQ(other.observedVoxelCount(), scene.predicted.observedVoxelCount());
  const MapView measured(MapViewKind::kMeasured, &scene.measured, nullptr);
  const MapView info(MapViewKind::kHierarchical, &scene.measured, &scene.predicted),
      other_info(MapViewKind::kHierarchical, &scene.measured, &other);
  const PlanningMaps maps{&scene.measured, &scene.predicted, &measured, &info},
      other_maps{&scene.measured, &other, &measured, &other_info};
  GainConfig scx;
  scx.set = GainSet::kScx;
  ASSERT_FALSE(scx.scx.confidence_weighting);
  ASSERT_EQ(scx.scx.unknown_weight, 0.0);
  auto totals = [&](const PlanningMaps& m, const GainConfig& g) {
    const ViewpointGain gain(m, scene.camera, kK, g);
    std::vector<double> out;
    for (int k = 0; k < 16; ++k) out.push_back(gain.at(k * M_PI / 8).total(g));
    return out;
  };
  const auto a = totals(maps, scx), b = totals(other_maps, scx);
  EXPECT_EQ(a, b);
  EXPECT_GT(a[0], 100) << "the predicted room east is worth something";
  // The network's content reaches this gain only through confidence weighting (or weights that
  // differ between the labels, or occlusion by the information view).
  GainConfig confident = scx;
  confident.scx.confidence_weighting = true;
  EXPECT_NE(totals(maps, confident)[0], totals(other_maps, confident)[0]);
  GainConfig free_only = scx;
  free_only.scx.predicted_occupied_weight = 0.0;
  EXPECT_NE(totals(maps, free_only)[0], totals(other_maps, free_only)[0]);
}

TEST(Gain, ScxRaysPassPredictedWallsUnlessOccludedByTheInformationView) {
  // With occlusion `measured`, the predicted partition does not hide the predicted space behind
  // it; with `information` (the hierarchical view) it does, and the count equals that of a map
  // with nothing predicted behind the partition.
  const DoorwayScene scene, cut(true, false);
  GainConfig g;
  g.set = GainSet::kScx;
  auto eastFree = [&](const DoorwayScene& s, GainOcclusion occlusion) {
    const MapView measured(MapViewKind::kMeasured, &s.measured, nullptr);
    const MapView info(MapViewKind::kHierarchical, &s.measured, &s.predicted);
    const PlanningMaps maps{&s.measured, &s.predicted, &measured, &info};
    GainConfig c = g;
    c.scx.occlusion = occlusion;
    return ViewpointGain(maps, s.camera, kK, c).at(0.0).predicted_free;
  };
  const double through = eastFree(scene, GainOcclusion::kMeasured);
  const double stopped = eastFree(scene, GainOcclusion::kInformation);
  EXPECT_GT(through, stopped + 100);
  EXPECT_EQ(stopped, eastFree(cut, GainOcclusion::kInformation));
  EXPECT_EQ(stopped, eastFree(cut, GainOcclusion::kMeasured));
}

TEST(InformativePlanner, RecordsTheCompletionShareAndTheConventionalChoiceOnTheSameTree) {
  const DoorwayScene scene;
  const MapView measured(MapViewKind::kMeasured, &scene.measured, nullptr);
  const MapView info(MapViewKind::kHierarchical, &scene.measured, &scene.predicted);
  const PlanningMaps with_prediction{&scene.measured, &scene.predicted, &measured, &info};
  PlannerConfig cfg;
  cfg.gain.set = GainSet::kScx;
  InformativePlanner scx(cfg, kK, 7);
  const PlannerDecision d = scx.plan(scene.camera, 0.0, with_prediction);
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kExplore);
  EXPECT_DOUBLE_EQ(d.completion_share, 1.0);
  // The conventional gain values the tree's branches by measured-unknown space: it would pick
  // another branch than scx's (which one depends on the tree: most branches of a small tree
  // share its first node).
  EXPECT_NE(d.conventional, PlannerDecision::Counterfactual::kSame);
  EXPECT_NE(d.conventional, PlannerDecision::Counterfactual::kNone);
  // The conventional planner with no predicted map records nothing.
  PlannerConfig conventional;
  const PlanningMaps measured_only{&scene.measured, nullptr, &measured, &measured};
  const PlannerDecision c = InformativePlanner(conventional, kK, 7).plan(scene.camera, 0.0, measured_only);
  EXPECT_TRUE(std::isnan(c.completion_share));
  EXPECT_EQ(c.conventional, PlannerDecision::Counterfactual::kNone);
  // The thesis gain with the conventional approach's view and an empty predicted map has no
  // completion terms: the conventional gain chooses as it does.
  PredictedMap empty(kV, FusionConfig{});
  const PlanningMaps empty_prediction{&scene.measured, &empty, &measured, &measured};
  PlannerConfig ssc;
  ssc.gain.set = GainSet::kSsc;
  const PlannerDecision e = InformativePlanner(ssc, kK, 7).plan(scene.camera, 0.0, empty_prediction);
  ASSERT_EQ(e.kind, PlannerDecision::Kind::kExplore);
  EXPECT_EQ(e.completion_share, 0.0);
  EXPECT_EQ(e.conventional, PlannerDecision::Counterfactual::kSame);
}

TEST(InformativePlanner, StopGainConventionalJudgesWorthFlyingByTheUnknownTheTreeCanMeasure) {
  // The doorway room with every unknown voxel around it predicted (free, p 0.2; walls 0.9):
  // the thesis gain discounts all of it (beta 0.225), the conventional count does not. At a
  // stop value above the thesis gain's best branch, `own` turns in place although the tree can
  // measure plenty; `conventional` flies the thesis gain's best branch all the same.
  DoorwayScene scene;
  std::vector<VoxelPrediction> west;
  for (int z = -1; z <= 30; ++z) {
    for (int y = -26; y <= 25; ++y) {
      for (int x = -63; x <= -26; ++x) {
        const bool shell = x == -63 || y == -26 || y == 25 || z == -1 || z == 30;
        west.push_back({Vec3i(x, y, z), shell ? 0.9f : 0.2f, 3, 1.0f});
      }
    }
  }
  scene.predicted.fuse(west);
  const MapView measured(MapViewKind::kMeasured, &scene.measured, nullptr);
  const MapView info(MapViewKind::kHierarchical, &scene.measured, &scene.predicted);
  const PlanningMaps maps{&scene.measured, &scene.predicted, &measured, &info};
  auto decide = [&](StopGain stop, double min_value) {
    PlannerConfig c;
    c.gain.set = GainSet::kSsc;
    c.stop_gain = stop;
    c.min_value = min_value;
    c.crumb_value = -1.0;  // the stop value alone
    return InformativePlanner(c, kK, 11).plan(scene.camera, 0.0, maps);
  };
  using K = PlannerDecision::Kind;
  const PlannerDecision any = decide(StopGain::kOwn, 0.0);
  ASSERT_EQ(any.kind, K::kExplore);
  const double own_best = any.value;
  ASSERT_GT(own_best, 0.0);
  // Just above the thesis gain's best: with `own` nothing is worth flying.
  const double stop = 1.5 * own_best;
  EXPECT_EQ(decide(StopGain::kOwn, stop).kind, K::kRotate);
  const PlannerDecision conv = decide(StopGain::kConventional, stop);
  ASSERT_EQ(conv.kind, K::kExplore) << "the conventional count on the same tree is above " << stop;
  EXPECT_EQ(conv.segment.end(), any.segment.end()) << "the branch flown is the gain set's best";
  EXPECT_EQ(conv.value, own_best);
  EXPECT_NE(conv.conventional, PlannerDecision::Counterfactual::kWouldNotFly);
  // Where even the conventional count is below the stop value, both turn.
  EXPECT_EQ(decide(StopGain::kConventional, 1e7).kind, K::kRotate);
  // Without a predicted map the conventional planner decides the same with either rule.
  const PlanningMaps measured_only{&scene.measured, nullptr, &measured, &measured};
  for (double min_value : {0.0, 50.0, 1e7}) {
    PlannerConfig a, b;
    a.min_value = b.min_value = min_value;
    a.crumb_value = b.crumb_value = -1.0;
    b.stop_gain = StopGain::kConventional;
    const PlannerDecision da = InformativePlanner(a, kK, 5).plan(scene.camera, 0.0, measured_only);
    const PlannerDecision db = InformativePlanner(b, kK, 5).plan(scene.camera, 0.0, measured_only);
    EXPECT_EQ(da.kind, db.kind) << min_value;
    EXPECT_EQ(da.segment.end(), db.segment.end()) << min_value;
  }
}

// A known room (6 × 6 m), a 1 m doorway east onto a known corridor that turns north and runs
// to y = 14 m, where unknown space begins.
void roomAndCorridor(TsdfMap* m) {
  setMeasured(m, vox(-3.3, -3.3, -0.2), vox(5.3, 14, 2.6), VoxelState::kOccupied);
  setMeasured(m, vox(-3, -3, 0.0), vox(3, 3, 2.3), VoxelState::kFree);
  setMeasured(m, vox(3, -0.5, 0.0), vox(3.5, 0.5, 2.3), VoxelState::kFree);  // doorway
  setMeasured(m, vox(3.5, -0.5, 0.0), vox(5, 14, 2.3), VoxelState::kFree);   // corridor
}

TEST(InformativePlanner, RoutesThroughADoorwayToAFrontierBeyondTheLocalBox) {
  // A known room (6 × 6 m), a 1 m doorway east onto a known corridor that turns north and runs
  // to y = 14 m, where unknown space begins: 9 m beyond the sampling box around the vehicle.
  TsdfMap m{TsdfMapConfig{}};
  roomAndCorridor(&m);
  const MapView view(MapViewKind::kMeasured, &m, nullptr);
  const PlanningMaps maps{&m, nullptr, &view, &view};
  auto run = [&](bool routing, std::vector<PlannerDecision::Kind>* kinds) {
    PlannerConfig c;
    c.frontier_routing = routing;
    InformativePlanner planner(c, kK, 3);
    Vec3d p(0, 0, 1.2);
    double yaw = 0, max_y = p.y();
    for (int k = 0; k < 60; ++k) {
      const PlannerDecision d = planner.plan(p, yaw, maps);
      kinds->push_back(d.kind);
      if (d.kind == PlannerDecision::Kind::kDone) break;
      if (d.kind == PlannerDecision::Kind::kRoute) {
        EXPECT_GE(traversableFraction(view, p, d.segment.end(), p, c.traversability), 1.0)
            << "every route leg passes the full check";
      }
      p = d.segment.end();
      yaw = d.segment.endYaw();
      max_y = std::max(max_y, p.y());
      if (d.kind == PlannerDecision::Kind::kExplore && p.y() > 10) break;  // at the frontier
    }
    return max_y;
  };
  std::vector<PlannerDecision::Kind> with, without;
  EXPECT_GT(run(true, &with), 11.0) << "routed down the corridor to the unknown";
  EXPECT_NE(std::find(with.begin(), with.end(), PlannerDecision::Kind::kRoute), with.end());
  EXPECT_EQ(with.front(), PlannerDecision::Kind::kRotate) << "it turns in place first";
  EXPECT_LT(run(false, &without), 6.0) << "without routing the tree never leaves its box";
  EXPECT_EQ(std::find(without.begin(), without.end(), PlannerDecision::Kind::kRoute), without.end());
}

TEST(InformativePlanner, TurnsInPlaceTheConfiguredNumberOfQuarterTurnsBeforeARoute) {
  // The room and corridor of the test above: nothing worth flying from the room's centre, a
  // frontier 14 m up the corridor. The planner turns turns_before_route quarter turns, then
  // routes; 0 routes at once.
  TsdfMap m{TsdfMapConfig{}};
  roomAndCorridor(&m);
  const MapView view(MapViewKind::kMeasured, &m, nullptr);
  const PlanningMaps maps{&m, nullptr, &view, &view};
  auto firstKinds = [&](int turns) {
    PlannerConfig c;
    c.turns_before_route = turns;
    InformativePlanner planner(c, kK, 3);
    Vec3d p(0, 0, 1.2);
    double yaw = 0;
    std::vector<PlannerDecision::Kind> kinds;
    for (int k = 0; k < 6; ++k) {
      const PlannerDecision d = planner.plan(p, yaw, maps);
      kinds.push_back(d.kind);
      if (d.kind == PlannerDecision::Kind::kRotate) {
        EXPECT_NEAR(std::remainder(d.segment.endYaw() - yaw - M_PI / 2, 2 * M_PI), 0.0, 1e-9);
        EXPECT_NEAR((d.segment.end() - p).norm(), 0.0, 1e-9) << "turns in place";
      }
      p = d.segment.end();
      yaw = d.segment.endYaw();
    }
    return kinds;
  };
  using K = PlannerDecision::Kind;
  EXPECT_EQ(firstKinds(4), (std::vector<K>{K::kRotate, K::kRotate, K::kRotate, K::kRotate,
                                            K::kRoute, K::kRoute}))
      << "a full turn (the default until session 21)";
  const auto one = firstKinds(1);
  EXPECT_EQ(std::vector<K>(one.begin(), one.begin() + 2), (std::vector<K>{K::kRotate, K::kRoute}))
      << "the default since session 21 (results/turn_abandon_check/)";
  EXPECT_EQ(PlannerConfig{}.turns_before_route, 1);
  const auto two = firstKinds(2);
  EXPECT_EQ(std::vector<K>(two.begin(), two.begin() + 3), (std::vector<K>{K::kRotate, K::kRotate, K::kRoute}));
  EXPECT_EQ(firstKinds(0).front(), K::kRoute);
  PlannerConfig bad;
  bad.turns_before_route = -1;
  try {
    bad.validate("planner");
    ADD_FAILURE() << "a negative number of turns was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planner.turns_before_route"), std::string::npos) << e.what();
  }
}

TEST(InformativePlanner, AGoalWhoseRouteWasGivenUpAbandonAfterDropsTimesCountsAsReached) {
  // The room and corridor: the route from the room's centre to the corridor's far end leaves
  // through the doorway in three legs. After its first leg a wall is measured across the corridor
  // (a later leg fails its check, the route is given up, the vehicle turns) and the vehicle is
  // carried back to the room's centre, where the wall turns out to be noise (the map is as
  // before). This happens to the first two routes. With abandon_after_drops 0 (the default) or 3
  // the planner plans the same route a third time and reaches the corridor's end; with 1 (2) the
  // goal counts as reached after the first (second) route given up and no route leads there again
  // — unless retry_abandoned: the corridor's end is the only frontier, so once it is set aside
  // nothing else is left and it is tried again, and reached by the third route.
  using K = PlannerDecision::Kind;
  auto fly = [](int abandon_after, bool retry = false) {
    TsdfMap clear{TsdfMapConfig{}}, walled{TsdfMapConfig{}};
    roomAndCorridor(&clear);
    roomAndCorridor(&walled);
    setMeasured(&walled, vox(3.5, 1.5, 0.0), vox(5, 1.8, 2.3), VoxelState::kOccupied);
    const MapView clear_view(MapViewKind::kMeasured, &clear, nullptr);
    const MapView walled_view(MapViewKind::kMeasured, &walled, nullptr);
    const PlanningMaps clear_maps{&clear, nullptr, &clear_view, &clear_view};
    const PlanningMaps walled_maps{&walled, nullptr, &walled_view, &walled_view};
    PlannerConfig c;
    c.frontier_route.abandon_after_drops = abandon_after;
    c.frontier_route.retry_abandoned = retry;
    InformativePlanner planner(c, kK, 3);
    const Vec3d centre(0, 0, 1.2);
    Vec3d p = centre;
    double yaw = 0, max_y = p.y();
    int routes_planned = 0, walls_left = 2;
    bool wall = false;
    for (int k = 0; k < 80; ++k) {
      const PlannerDecision d = planner.plan(p, yaw, wall ? walled_maps : clear_maps);
      if (d.kind == K::kDone) break;
      p = d.segment.end();
      yaw = d.segment.endYaw();
      max_y = std::max(max_y, p.y());
      if (wall && d.kind != K::kRoute) wall = false, p = centre;  // given up: carried back
      if (d.kind == K::kRoute && d.route_length_m > 0) {
        ++routes_planned;
        EXPECT_LT(d.segment.end().y(), 1.0) << "its first leg ends before the walled stretch";
        if (walls_left > 0) wall = true, --walls_left;
      }
      if (p.y() > 10) break;  // at the frontier
    }
    return std::make_pair(max_y, routes_planned);
  };
  for (int after : {0, 3}) {
    const auto [max_y, routes] = fly(after);
    EXPECT_GT(max_y, 10.0) << after << ": routed to the goal again, reachable after all";
    EXPECT_EQ(routes, 3) << after;
  }
  for (int after : {1, 2}) {
    const auto [max_y, routes] = fly(after);
    EXPECT_LT(max_y, 3.0) << after << ": the goal given up counts as reached";
    EXPECT_EQ(routes, after) << after;
    const auto [retried_max_y, retried_routes] = fly(after, true);
    EXPECT_GT(retried_max_y, 10.0) << after << ": nothing else left, the goal is tried again";
    EXPECT_EQ(retried_routes, 3) << after;
  }
  PlannerConfig bad;
  bad.frontier_route.abandon_after_drops = -1;
  try {
    bad.validate("planner");
    ADD_FAILURE() << "a negative count was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planner.frontier_route.abandon_after_drops"),
              std::string::npos)
        << e.what();
  }
}

TEST(InformativePlanner, WithCrumbNearGoalTheFrontierARouteEndedAtIsExploredAtTheCrumbValue) {
  // The room and corridor, with an unknown pocket 1 m deep along the room's west wall: two
  // frontiers. A stop value above anything either is worth, a crumb of 1. The planner turns,
  // routes to one of them and flies the route to its end. There, with crumb_near_goal_m, it
  // explores the frontier it came for (a branch worth the crumb); without (0, the rule before
  // session 23), it
  // turns and routes on to the other frontier — results/route_switch_legs/' large_flat 102
  // seed 3, which left the doorway of two unseen rooms that way.
  using K = PlannerDecision::Kind;
  TsdfMap m{TsdfMapConfig{}};
  roomAndCorridor(&m);
  setUnknown(&m, vox(-3, -3, 0.0), vox(-2, 3, 2.3));
  const MapView view(MapViewKind::kMeasured, &m, nullptr);
  const PlanningMaps maps{&m, nullptr, &view, &view};
  // The decisions from the first one after the first route's last leg, and where it ended.
  auto afterFirstRoute = [&](double near_goal_m) {
    PlannerConfig c;
    c.min_value = 1e9;
    c.crumb_value = 1.0;
    c.crumb_near_goal_m = near_goal_m;
    InformativePlanner planner(c, kK, 3);
    Vec3d p(0, 0, 1.2);
    double yaw = 0;
    std::vector<PlannerDecision> after;
    Vec3d goal = p;
    K last = K::kDone;
    for (int k = 0; k < 60 && after.size() < 2; ++k) {
      const PlannerDecision d = planner.plan(p, yaw, maps);
      if (!after.empty() || (last == K::kRoute && d.kind != K::kRoute)) {
        if (after.empty()) goal = p;
        after.push_back(d);
      }
      last = d.kind;
      p = d.segment.end();
      yaw = d.segment.endYaw();
    }
    return std::make_pair(after, goal);
  };
  const auto [with, goal] = afterFirstRoute(3.0);
  ASSERT_EQ(with.size(), 2u) << "a route was flown to its end";
  EXPECT_EQ(with[0].kind, K::kExplore) << "the frontier it came for";
  EXPECT_GE(with[0].value, 1.0);
  EXPECT_LT(with[0].value, 1e9);
  const auto [without, goal_without] = afterFirstRoute(0.0);
  ASSERT_EQ(without.size(), 2u);
  EXPECT_LT((goal_without - goal).norm(), 1e-9) << "the same route, to the same goal";
  EXPECT_EQ(without[0].kind, K::kRotate);
  EXPECT_EQ(without[1].kind, K::kRoute);
  EXPECT_GT(without[1].route_length_m, 0.0) << "a new route, to the other frontier";
  EXPECT_EQ(PlannerConfig{}.crumb_near_goal_m, 3.0) << "the default since session 23";
  // Without a crumb value the distance changes nothing: min_value stays the stop value.
  PlannerConfig no_crumb;
  no_crumb.crumb_value = -1.0;
  no_crumb.crumb_near_goal_m = 3.0;
  EXPECT_EQ(no_crumb.crumbValue(), no_crumb.min_value);
  PlannerConfig bad;
  bad.crumb_near_goal_m = -1.0;
  EXPECT_NE(test::invalidArgumentMessage([&] { bad.validate("planner"); })
                .find("planner.crumb_near_goal_m"),
            std::string::npos);
}

TEST(FrontierRoute, WithShiftedCellsARouteThreadsADoorwayTwoRowsOfCellsStraddle) {
  // Two known rooms, x in [-3, 0) and [0.24, 3], parted by a wall 3 voxels thick with a doorway
  // 8 voxels (0.64 m) wide, and unknown space beyond the second room's east end. The doorway's
  // centre line lies on a boundary between two rows of the route grid's 0.24 m cells, so the
  // nearest cell centres are 0.12 m off it, while a 0.25 m sphere passes the opening only within
  // 0.07 m of it (its cube check: 0.32 - 0.25). Without shifted cells no route reaches the
  // frontier; with them one does, through the doorway, and every leg passes the vehicle's check.
  TsdfMap m{TsdfMapConfig{}};
  setMeasured(&m, vox(-3.3, -2.3, -0.2), vox(3.6, 2.3, 2.6), VoxelState::kOccupied);
  setMeasured(&m, vox(-3, -2, 0.0), vox(-0.01, 2, 2.3), VoxelState::kFree);
  setMeasured(&m, vox(0.24, -2, 0.0), vox(3, 2, 2.3), VoxelState::kFree);
  const Aabb extent = m.layer().boundsM();
  const double cell = FrontierRouteConfig{}.cell_m;
  // The route grid's rows in y start at the extent's corner: a boundary between two rows near 0.
  const double door_y = extent.min.y() + std::round((0.0 - extent.min.y()) / cell) * cell;
  setMeasured(&m, vox(0.0, door_y - 0.32 + 0.01, 0.0), vox(0.23, door_y + 0.32 - 0.01, 2.0),
              VoxelState::kFree);
  // Unknown beyond x = 3.
  setUnknown(&m, vox(3.05, -2, 0.0), vox(3.6, 2, 2.3));
  ASSERT_EQ(m.layer().boundsM().min, extent.min) << "the door changed no block";
  const MapView view(MapViewKind::kMeasured, &m, nullptr);
  const Vec3d from(-2, 0, 1.2);
  TraversabilityConfig tc;
  FrontierRouteConfig fc;
  EXPECT_TRUE(fc.shift_cells) << "the default since session 23";
  fc.shift_cells = false;
  EXPECT_FALSE(routeToFrontier(view, from, extent, 0.5, 2.0, tc, fc, {}).has_value())
      << "no cell of the doorway passes the check";
  fc.shift_cells = true;
  const auto r = routeToFrontier(view, from, extent, 0.5, 2.0, tc, fc, {});
  ASSERT_TRUE(r.has_value());
  EXPECT_GT(r->waypoints.back().x(), 0.24) << "a frontier of the second room";
  Vec3d at = from;
  for (const Vec3d& w : r->waypoints) {
    EXPECT_TRUE(pointKnownFree(view, w, at, tc)) << w.transpose();
    EXPECT_GE(traversableFraction(view, at, w, at, tc), 1.0) << at.transpose() << " -> " << w.transpose();
    if (at.x() < 0.12 && w.x() >= 0.12) {  // the leg through the wall
      const double y = at.y() + (w.y() - at.y()) * (0.12 - at.x()) / (w.x() - at.x());
      EXPECT_LT(std::abs(y - door_y), 0.07) << "through the doorway, near its centre line";
    }
    at = w;
  }
}

TEST(FrontierRoute, ChoosesTheFrontierSeeingMoreUnknownPerRouteLengthAndSkipsReachedGoals) {
  // A known hall 20 × 4 m; unknown space beyond its open west end (4 m wide) and beyond a 1 m
  // gap in its east wall: the wide frontier wins although it is farther (its cells see more
  // unknown space); once reached, the other; once both are reached, none.
  TsdfMap m{TsdfMapConfig{}};
  setMeasured(&m, vox(-10.3, -2.3, -0.2), vox(10.3, 2.3, 2.6), VoxelState::kOccupied);
  setMeasured(&m, vox(-10.3, -2, 0.0), vox(10, 2, 2.3), VoxelState::kFree);
  // Unknown beyond both ends: clear those voxels.
  for (const auto& [lo, hi] : {std::make_pair(vox(-10.6, -2.3, -0.2), vox(-10.3, 2.3, 2.6)),
                               std::make_pair(vox(10.0, -0.5, 0.0), vox(10.6, 0.5, 2.3))}) {
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x)
          if (TsdfVoxel* t = const_cast<TsdfVoxel*>(m.layer().voxel(Vec3i(x, y, z)))) t->weight = 0;
  }
  const MapView view(MapViewKind::kMeasured, &m, nullptr);
  const Vec3d from(3, 0, 1.2);
  TraversabilityConfig tc;
  FrontierRouteConfig fc;
  const Aabb extent = m.layer().boundsM();
  const auto west = routeToFrontier(view, from, extent, 0.5, 2.0, tc, fc, {});
  ASSERT_TRUE(west.has_value());
  // A goal is the cluster's nearest cell: the first that sees the unknown, sight_m (2 m) short.
  EXPECT_LT(west->waypoints.back().x(), -8.0) << "the wide frontier, 13 m away";
  EXPECT_GT(west->cluster_cells, 4);
  EXPECT_NEAR(west->length_m, (west->waypoints.back() - from).norm(), 0.5) << "a straight hall";
  const auto east = routeToFrontier(view, from, extent, 0.5, 2.0, tc, fc, {west->waypoints.back()});
  ASSERT_TRUE(east.has_value());
  EXPECT_GT(east->waypoints.back().x(), 8.0) << "the west goal was reached: the slit";
  EXPECT_GT(west->unknown_seen, 2 * east->unknown_seen) << "a 4 m opening against a 1 m slit";
  EXPECT_FALSE(routeToFrontier(view, from, extent, 0.5, 2.0, tc, fc,
                               {west->waypoints.back(), east->waypoints.back()})
                   .has_value());
}

TEST(FrontierRoute, WithLegsValidatedEveryLegPassesTheChecksTheVehicleMakesBeforeFlyingIt) {
  // A known hall 12 x 6 m with one-voxel posts at random (thin table legs, chair legs), unknown
  // beyond its east end. The reference is the check the planner makes before it flies a route's
  // next leg from where the vehicle stands (InformativePlanner: the leg's end known free, the
  // leg traversable, both from its start). The grid search checks cells, not the steps between
  // them, so without validate_legs some routes hold a step that check refuses (a diagonal step
  // between two traversable cell centres, passing a post inside the safety margin): the
  // vehicle flies to it, drops the route, and plans the same again (results/retry_check/,
  // large_flat 103 seed 2: 37 times in 290 s). With it, none does, and a route is still found.
  TraversabilityConfig tc;
  FrontierRouteConfig before, validated;
  EXPECT_TRUE(validated.validate_legs) << "the default since session 22 (legs_check.yaml)";
  before.validate_legs = false;
  auto refusedLegs = [&](const MapView& view, const Vec3d& from, const FrontierRoute& r) {
    int refused = 0;
    for (size_t k = 0; k < r.waypoints.size(); ++k) {
      const Vec3d a = k ? r.waypoints[k - 1] : from;
      const Vec3d& b = r.waypoints[k];
      refused += !(pointKnownFree(view, b, a, tc) && traversableFraction(view, a, b, a, tc) >= 1.0);
    }
    return refused;
  };
  int refused_before = 0, routes_before = 0, routes_validated = 0, re_searched = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed);
    TsdfMap m{TsdfMapConfig{}};
    setMeasured(&m, vox(-6.3, -3.3, -0.2), vox(6.3, 3.3, 2.6), VoxelState::kOccupied);
    setMeasured(&m, vox(-6, -3, 0.0), vox(6, 3, 2.3), VoxelState::kFree);
    for (int z = vox(0, 0, 0.0).z(); z <= vox(0, 0, 2.3).z(); ++z)
      for (int y = vox(0, -3, 0).y(); y <= vox(0, 3, 0).y(); ++y)
        for (int x = vox(6.0, 0, 0).x(); x <= vox(6.6, 0, 0).x(); ++x)
          m.layer().allocateVoxel(Vec3i(x, y, z)).weight = 0;
    for (int k = 0; k < 60; ++k) {
      const Vec3d post(rng.uniform(-4.0, 4.0), rng.uniform(-2.7, 2.7), 0.0);
      setMeasured(&m, vox(post.x(), post.y(), 0.0), vox(post.x(), post.y(), 2.3),
                  VoxelState::kOccupied);
    }
    const MapView view(MapViewKind::kMeasured, &m, nullptr);
    const Vec3d from(-5.5, rng.uniform(-2.5, 2.5), 1.2);
    if (!pointKnownFree(view, from, from, tc)) continue;
    const Aabb extent = m.layer().boundsM();
    if (const auto r = routeToFrontier(view, from, extent, 0.5, 2.0, tc, before, {})) {
      ++routes_before;
      EXPECT_EQ(r->searches, 1);
      refused_before += refusedLegs(view, from, *r);
    }
    if (const auto r = routeToFrontier(view, from, extent, 0.5, 2.0, tc, validated, {})) {
      ++routes_validated;
      re_searched += r->searches > 1;
      EXPECT_EQ(refusedLegs(view, from, *r), 0) << "seed " << seed;
      EXPECT_GT(r->waypoints.back().x(), 3.0) << "seed " << seed << ": the east frontier";
    }
  }
  EXPECT_GT(refused_before, 0) << "the defect this key removes does not show here";
  EXPECT_GT(re_searched, 0);
  EXPECT_GE(routes_validated, routes_before * 3 / 4) << "checking legs must not lose most routes";
  RecordProperty("legs_refused_before", refused_before);
  std::printf("of %d / %d routes (before / validated): %d legs refused before, %d validated "
              "routes searched again\n",
              routes_before, routes_validated, refused_before, re_searched);
}

TEST(FrontierRoute, UnseenSpaceBehindAWallIsNoFrontierButAGapOntoItIs) {
  // A known room 6 × 4 m whose north wall is one voxel thick, with unseen space right behind it:
  // no cell of the room is a frontier (a camera there sees the wall; an earlier rule probed fixed
  // distances past the checked sphere and routed the vehicle to every such wall). Open a 1 m
  // gap in that wall: the cells that look through it are.
  auto room = [](bool gap) {
    TsdfMap m{TsdfMapConfig{}};
    setMeasured(&m, vox(-3.3, -2.3, -0.2), vox(3.3, 2.0, 2.6), VoxelState::kOccupied);
    setMeasured(&m, vox(-3, -2, 0.0), vox(3, 1.95, 2.3), VoxelState::kFree);
    if (gap) {
      for (int z = vox(0, 0, 0.0).z(); z <= vox(0, 0, 2.3).z(); ++z)
        for (int x = vox(-0.5, 0, 0).x(); x <= vox(0.5, 0, 0).x(); ++x)
          m.layer().allocateVoxel(Vec3i(x, vox(0, 2.0, 0).y(), z)).weight = 0;
    }
    return m;
  };
  const Vec3d from(-2, -1.5, 1.2);
  TraversabilityConfig tc;
  FrontierRouteConfig fc;
  const TsdfMap closed = room(false);
  const MapView closed_view(MapViewKind::kMeasured, &closed, nullptr);
  EXPECT_FALSE(routeToFrontier(closed_view, from, closed.layer().boundsM(), 0.5, 2.0, tc, fc, {})
                   .has_value());
  const TsdfMap open = room(true);
  const MapView open_view(MapViewKind::kMeasured, &open, nullptr);
  const auto r = routeToFrontier(open_view, from, open.layer().boundsM(), 0.5, 2.0, tc, fc, {});
  ASSERT_TRUE(r.has_value());
  const Vec3d goal = r->waypoints.back();
  EXPECT_LT(std::abs(goal.x()), 2.0) << "in front of the gap";
  EXPECT_GT(goal.y(), -0.5);
  for (size_t k = 0; k < r->waypoints.size(); ++k) {
    const Vec3d a = k ? r->waypoints[k - 1] : from;
    EXPECT_GE(traversableFraction(open_view, a, r->waypoints[k], from, tc), 1.0);
  }
}

TEST(InformativePlanner, NeverEndsASegmentInUnseenSpaceInsideTheClearingRadius) {
  // Known free ahead (x ≥ 0), unseen behind: the clearing radius lets the vehicle cross unknown
  // space right beside it, but no segment may end there — a viewpoint 0.5 m behind the camera
  // looks at plenty of unknown space and flew the vehicle backwards into unmeasured walls.
  TsdfMap m{TsdfMapConfig{}};
  setMeasured(&m, vox(0.0, -3, -0.2), vox(6, 3, 2.6), VoxelState::kOccupied);
  setMeasured(&m, vox(0.0, -2.7, 0.0), vox(5.7, 2.7, 2.3), VoxelState::kFree);
  for (int z = vox(0, 0, -0.2).z(); z <= vox(0, 0, 2.6).z(); ++z)  // x = 0 wall: open
    for (int y = vox(0, -2.7, 0).y(); y <= vox(0, 2.7, 0).y(); ++y)
      if (TsdfVoxel* t = const_cast<TsdfVoxel*>(m.layer().voxel(Vec3i(vox(0, 0, 0).x(), y, z)))) t->weight = 0;
  const MapView view(MapViewKind::kMeasured, &m, nullptr);
  const PlanningMaps maps{&m, nullptr, &view, &view};
  PlannerConfig c;
  InformativePlanner planner(c, kK, 4);
  Vec3d p(0.5, 0.0, 1.2);
  double yaw = 0;
  int explored = 0;
  for (int k = 0; k < 12; ++k) {
    const PlannerDecision d = planner.plan(p, yaw, maps);
    if (d.kind == PlannerDecision::Kind::kExplore) {
      ++explored;
      EXPECT_TRUE(pointKnownFree(view, d.segment.end(), p, c.traversability))
          << "decision " << k << " ends at " << d.segment.end().transpose();
    }
    p = d.segment.end();
    yaw = d.segment.endYaw();
  }
  EXPECT_GT(explored, 0);
}

TEST(InformativePlanner, SameSeedSameDecisions) {
  Hall hall(Vec3d(0, 1, 0));
  const MapView view(MapViewKind::kMeasured, &hall.measured, nullptr);
  const PlanningMaps maps{&hall.measured, nullptr, &view, &view};
  const CameraIntrinsics K = CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2);
  InformativePlanner a(PlannerConfig{}, K, 5), b(PlannerConfig{}, K, 5);
  const PlannerDecision da = a.plan(Vec3d(0, 0, 1.2), 0, maps), db = b.plan(Vec3d(0, 0, 1.2), 0, maps);
  EXPECT_EQ(da.segment.end(), db.segment.end());
  EXPECT_EQ(da.value, db.value);
}

}  // namespace
}  // namespace foresight
