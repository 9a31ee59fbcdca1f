// The measured map on analytic scenes: distances against closed-form SDFs, the fast integrator
// against the per-ray reference, invalid input, threads, serialisation, surface extraction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <tuple>

#include "analytic_scenes.h"
#include "foresight/common/random.h"
#include "foresight/mapping/map_serialization.h"
#include "foresight/mapping/mesh_extraction.h"
#include "foresight/mapping/tsdf_integrator.h"
#include "foresight/mapping/voxel_ray.h"
#include "foresight/sim/rgbd_camera.h"

namespace foresight {
namespace {

constexpr double kV = 0.08;

// A 6 x 5 x 3 m room, optionally with a pillar (radius 0.4) and a ball (radius 0.5).
struct AnalyticRoom {
  Vec3d lo{0, 0, 0}, hi{6, 5, 3};
  Vec2d pillar{4.2, 1.5};
  double pillar_r = 0.4;
  Vec3d ball{1.6, 3.4, 1.2};
  double ball_r = 0.5;
  bool with_pillar = true, with_ball = true;

  // Signed distance to the nearest surface, positive in free space.
  double sdf(const Vec3d& p) const {
    const Vec3d in_lo = p - lo, in_hi = hi - p;
    double room = std::min(in_lo.minCoeff(), in_hi.minCoeff());
    if (room < 0) {  // inside a wall: distance to the free box
      const Vec3d q = p.cwiseMax(lo).cwiseMin(hi);
      room = -(p - q).norm();
    }
    const double inf = std::numeric_limits<double>::infinity();
    const double cyl = with_pillar ? std::hypot(p.x() - pillar.x(), p.y() - pillar.y()) - pillar_r : inf;
    const double sph = with_ball ? (p - ball).norm() - ball_r : inf;
    return std::min({room, cyl, sph});
  }

  Scene scene() const {
    const double t = 0.2;
    std::vector<SceneObject> o;
    o.push_back(test::boxObject("floor", SemanticClass::kFloor, Vec3d(-t, -t, -t), Vec3d(6 + t, 5 + t, 0)));
    o.push_back(test::boxObject("ceiling", SemanticClass::kCeiling, Vec3d(-t, -t, 3), Vec3d(6 + t, 5 + t, 3 + t)));
    o.push_back(test::boxObject("w0", SemanticClass::kWall, Vec3d(-t, 0, 0), Vec3d(0, 5, 3)));
    o.push_back(test::boxObject("w1", SemanticClass::kWall, Vec3d(6, 0, 0), Vec3d(6 + t, 5, 3)));
    o.push_back(test::boxObject("w2", SemanticClass::kWall, Vec3d(-t, -t, 0), Vec3d(6 + t, 0, 3)));
    o.push_back(test::boxObject("w3", SemanticClass::kWall, Vec3d(-t, 5, 0), Vec3d(6 + t, 5 + t, 3)));
    if (with_pillar) {
      SceneObject p;
      p.name = "pillar";
      p.semantic_class = SemanticClass::kFurniture;
      p.mesh = makeCylinder(Vec3d(pillar.x(), pillar.y(), 0), pillar_r, 3.0, 96);
      o.push_back(p);
    }
    if (with_ball) {
      SceneObject b;
      b.name = "ball";
      b.semantic_class = SemanticClass::kObjects;
      b.mesh = makeSphere(ball, ball_r, 48, 96);
      o.push_back(b);
    }
    return test::sceneOf("analytic_room", o, Vec3d(-0.5, -0.5, -0.5), Vec3d(6.5, 5.5, 3.5));
  }

  std::vector<Transform> poses(int n, uint64_t seed) const {
    Rng rng(seed);
    std::vector<Transform> out;
    while (int(out.size()) < n) {
      const Vec3d p(rng.uniform(0.5, 5.5), rng.uniform(0.5, 4.5), rng.uniform(0.8, 2.2));
      if (sdf(p) < 0.5) continue;
      Transform T_W_B = Transform::Identity();
      T_W_B.translation() = p;
      T_W_B.linear() = (Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vec3d::UnitZ()) *
                        Eigen::AngleAxisd(rng.uniform(-0.3, 0.3), Vec3d::UnitY()))
                           .toRotationMatrix();
      out.push_back(T_W_B * defaultCameraMount());
    }
    return out;
  }
};

RgbdCameraConfig cameraConfig(int width, int height) {
  RgbdCameraConfig c;
  c.intrinsics = CameraIntrinsics::fromHorizontalFov(width, height, M_PI / 2);
  c.noise.enabled = false;
  return c;
}

// The analytic room seen from `n` seeded poses at 320x240 without noise, integrated by the
// projective integrator with default settings.
TsdfMap integratedRoom(int n, uint64_t seed, const AnalyticRoom& room = AnalyticRoom{}) {
  const Scene scene = room.scene();
  const RgbdCameraConfig cc = cameraConfig(320, 240);
  const RgbdCamera camera(scene, cc);
  TsdfMap map{TsdfMapConfig{}};
  const ProjectiveTsdfIntegrator integrator(TsdfIntegratorConfig{}, cc.intrinsics);
  const auto poses = room.poses(n, seed);
  for (size_t i = 0; i < poses.size(); ++i) integrator.integrate(camera.render(poses[i], 0, i), &map);
  return map;
}

// The box room alone, with the cylinder, with the sphere: 50 poses each.
class AnalyticDistance : public ::testing::TestWithParam<int> {};

TEST_P(AnalyticDistance, MatchesTheClosedFormSdfWithinHalfAVoxel) {
  AnalyticRoom room;
  room.with_pillar = GetParam() == 1;
  room.with_ball = GetParam() == 2;
  const TsdfMap map = integratedRoom(50, 3, room);
  double sum2 = 0;
  int64_t n = 0;
  const double trunc = map.config().truncation_m;
  for (const Vec3i& b : map.layer().sortedBlockIndices()) {
    const auto* block = map.layer().block(b);
    for (int l = 0; l < kVoxelsPerBlock; ++l) {
      const TsdfVoxel& v = block->voxels[size_t(l)];
      if (v.weight < map.config().min_weight) continue;
      const double truth = room.sdf(voxelCenter(voxelOfLocal(b, l), kV));
      if (std::abs(truth) >= trunc || std::abs(v.distance) >= trunc) continue;  // the band
      sum2 += (v.distance - truth) * (v.distance - truth);
      ++n;
    }
  }
  ASSERT_GT(n, 20000) << "the band must be well observed";
  const double rmse = std::sqrt(sum2 / n);
  EXPECT_LT(rmse, 0.5 * kV) << "RMSE " << rmse << " m over " << n << " voxels";
  std::printf("TSDF band RMSE %.4f m over %lld voxels (normal projection)\n", rmse, (long long)n);
}

INSTANTIATE_TEST_SUITE_P(Scenes, AnalyticDistance, ::testing::Values(0, 1, 2),
                         [](const auto& p) {
                           return std::string(p.param == 0 ? "box_room"
                                              : p.param == 1 ? "cylinder" : "sphere");
                         });

// Under Voxblox's along-ray distance the two schemes agree on >= 99 % of states. With normal
// projection (the default) they agree on ~98.3 %: the per-ray reference smears distances across
// silhouettes (a voxel beside an object gets the negative distance of rays that hit the object
// just before it), which the per-voxel projection does not; see the distance test for which is
// closer to the truth.
TEST(TsdfIntegrator, FastAndReferenceAgreeOnStates) {
  const AnalyticRoom room;
  const Scene scene = room.scene();
  const RgbdCameraConfig cc = cameraConfig(320, 240);
  const RgbdCamera camera(scene, cc);
  TsdfMap fast{TsdfMapConfig{}}, ref{TsdfMapConfig{}};
  TsdfIntegratorConfig c;
  c.normal_projection = false;
  const ProjectiveTsdfIntegrator a(c, cc.intrinsics);
  const RaycastTsdfIntegrator b(c, cc.intrinsics);
  const auto poses = room.poses(12, 8);
  for (size_t i = 0; i < poses.size(); ++i) {
    const RgbdFrame f = camera.render(poses[i], 0, i);
    a.integrate(f, &fast);
    b.integrate(f, &ref);
  }
  // States are compared where both integrators observed the voxel; the reference also observes
  // a shell around the frustum that its rays cross but whose centres project outside the image.
  int64_t both = 0, agree = 0, only_one = 0;
  for (const TsdfMap* m : {&fast, &ref}) {
    for (const Vec3i& bi : m->layer().sortedBlockIndices()) {
      for (int l = 0; l < kVoxelsPerBlock; ++l) {
        const Vec3i v = voxelOfLocal(bi, l);
        const VoxelState sf = fast.state(v), sr = ref.state(v);
        if (sf == VoxelState::kUnknown && sr == VoxelState::kUnknown) continue;
        // Count each voxel once: from the fast map, or from the reference if fast lacks it.
        if (m == &ref && sf != VoxelState::kUnknown) continue;
        if (sf == VoxelState::kUnknown || sr == VoxelState::kUnknown) {
          ++only_one;
        } else {
          ++both;
          agree += sf == sr;
        }
      }
    }
  }
  const double fraction = double(agree) / double(both);
  EXPECT_GE(fraction, 0.99) << agree << " agree of " << both << " observed by both, " << only_one
                            << " by one only";
  // The shell is ~20 % of the voxels both observe (31182 of 155820 here): the behind-surface
  // limit removed the far part of the band behind surfaces, which both used to observe.
  EXPECT_LT(only_one, both / 4);
  EXPECT_GT(both, 100000);
}

TEST(TsdfIntegrator, IgnoresInvalidDepths) {
  const CameraIntrinsics K = CameraIntrinsics::fromHorizontalFov(64, 48, M_PI / 2);
  RgbdFrame f;
  f.depth = DepthImage(64, 48, 0.0f);
  const float bad[] = {0.0f, -1.0f, std::nanf(""), std::numeric_limits<float>::infinity(), 0.05f};
  for (size_t i = 0; i < f.depth.size(); ++i) f.depth.data[i] = bad[i % 5];
  TsdfIntegratorConfig c;
  TsdfMap map{TsdfMapConfig{}};
  ProjectiveTsdfIntegrator(c, K).integrate(f, &map);
  RaycastTsdfIntegrator(c, K).integrate(f, &map);
  EXPECT_EQ(map.observedVoxelCount(), 0u);
  // Valid pixels among invalid ones: the map stays finite, and only the valid rays count.
  for (size_t i = 0; i < f.depth.size(); i += 7) f.depth.data[i] = 2.0f;
  ProjectiveTsdfIntegrator(c, K).integrate(f, &map);
  EXPECT_GT(map.observedVoxelCount(), 0u);
  for (const Vec3i& b : map.layer().sortedBlockIndices()) {
    for (const auto& v : map.layer().block(b)->voxels) {
      ASSERT_TRUE(std::isfinite(v.distance) && std::isfinite(v.weight));
    }
  }
  // Beyond max range with carving off: nothing.
  TsdfMap far{TsdfMapConfig{}};
  c.carve_beyond_max_range = false;
  RgbdFrame g;
  g.depth = DepthImage(64, 48, 7.0f);
  ProjectiveTsdfIntegrator(c, K).integrate(g, &far);
  EXPECT_EQ(far.observedVoxelCount(), 0u);
}

TEST(TsdfIntegrator, ResultDoesNotDependOnThreadCount) {
  const AnalyticRoom room;
  const Scene scene = room.scene();
  RgbdCameraConfig cc = cameraConfig(320, 240);
  cc.noise.enabled = true;
  const RgbdCamera camera(scene, cc);
  const auto poses = room.poses(6, 21);
  std::string first;
  for (int threads : {1, 2, 3}) {
    TsdfIntegratorConfig c;
    c.num_threads = threads;
    TsdfMap map{TsdfMapConfig{}};
    const ProjectiveTsdfIntegrator integrator(c, cc.intrinsics);
    for (size_t i = 0; i < poses.size(); ++i) integrator.integrate(camera.render(poses[i], 5, i), &map);
    const std::string bytes = serializeTsdfMap(map);
    if (first.empty()) first = bytes;
    EXPECT_EQ(bytes, first) << threads << " threads";
  }
}

// Passes that follow the map (the replay's first-seen times) visit only blocks marked since
// their last run: every block a frame changes must be marked, by both integrators. (The
// surface-point pass also marks the existing blocks it writes through unmarked lookups; in
// these frames those are always among the frame's walked blocks, so that mark is not what
// this test exercises.)
template <typename Integrator>
void expectChangedBlocksMarked(int threads) {
  const AnalyticRoom room;
  const Scene scene = room.scene();
  RgbdCameraConfig cc = cameraConfig(160, 120);
  cc.noise.enabled = true;
  const RgbdCamera camera(scene, cc);
  const auto poses = room.poses(8, 33);
  TsdfIntegratorConfig c;
  c.num_threads = threads;
  const Integrator integrator(c, cc.intrinsics);
  TsdfMap map{TsdfMapConfig{}};
  int changed_blocks = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    std::map<std::tuple<int, int, int>, std::vector<float>> before;
    map.layer().forEachBlock([&](const Block<TsdfVoxel>& b) {
      std::vector<float>& v = before[{b.index.x(), b.index.y(), b.index.z()}];
      for (const TsdfVoxel& x : b.voxels) v.insert(v.end(), {x.distance, x.weight});
    });
    const uint64_t since = map.layer().advanceTick() + 1;
    integrator.integrate(camera.render(poses[i], 2, i), &map);
    map.layer().forEachBlock([&](const Block<TsdfVoxel>& b) {
      const auto it = before.find({b.index.x(), b.index.y(), b.index.z()});
      bool changed = it == before.end();
      for (int k = 0; !changed && k < kVoxelsPerBlock; ++k) {
        changed = b.voxels[size_t(k)].distance != it->second[size_t(2 * k)] ||
                  b.voxels[size_t(k)].weight != it->second[size_t(2 * k + 1)];
      }
      if (!changed) return;
      ++changed_blocks;
      EXPECT_GE(b.modified_tick, since) << "frame " << i << ", block " << b.index.transpose();
    });
  }
  EXPECT_GT(changed_blocks, 20);
}

TEST(TsdfIntegrator, MarksEveryBlockAFrameChanges) {
  expectChangedBlocksMarked<ProjectiveTsdfIntegrator>(1);
  expectChangedBlocksMarked<ProjectiveTsdfIntegrator>(2);
  expectChangedBlocksMarked<RaycastTsdfIntegrator>(1);
}

TEST(BlockLayer, TicksTellWhichBlocksWereWrittenSinceAPassLastRan) {
  BlockLayer<TsdfVoxel> layer(0.1);
  layer.allocateVoxel(Vec3i(1, 1, 1)).weight = 1.0f;
  Block<TsdfVoxel>* far = layer.allocateBlock(Vec3i(5, 0, 0));
  uint64_t next = 0;
  auto pass = [&] {  // the indices a pass that follows the layer visits
    std::vector<int> xs;
    const uint64_t since = next;
    next = layer.advanceTick() + 1;
    layer.forEachBlock([&](const Block<TsdfVoxel>& b) {
      if (b.modified_tick >= since) xs.push_back(b.index.x());
    });
    std::sort(xs.begin(), xs.end());
    return xs;
  };
  EXPECT_EQ(pass(), (std::vector<int>{0, 5})) << "a first pass sees every block";
  EXPECT_TRUE(pass().empty());
  layer.block(Vec3i(0, 0, 0))->voxels[0].weight = 2.0f;  // an unmarked lookup marks nothing
  EXPECT_TRUE(pass().empty());
  layer.markModified(far);
  EXPECT_EQ(pass(), (std::vector<int>{5}));
  layer.allocateVoxel(Vec3i(2, 2, 2));  // a write through allocateVoxel marks its block
  layer.allocateBlock(Vec3i(-3, 0, 0));  // and a new block is new
  EXPECT_EQ(pass(), (std::vector<int>{-3, 0}));
}

// A corridor wall (x in [3, 3.12]) with a 0.9 m doorway (y in [0, 0.9]) into a room, seen once
// straight through the doorway and then edge-on by a camera flying up the corridor towards it,
// as a vehicle does. The edge-on views see the wall at ~84° incidence: with normal projection
// the truncation bounds the projected distance, so a voxel in the doorway that the near jamb
// hides gets a small negative distance although it lies up to a metre behind the wall along
// the ray — the doorway closes to the planner. The behind-surface limit (along the ray) keeps
// it open.
struct DoorwayCounts {
  int occupied = 0, free = 0, unknown = 0;
};
template <typename Integrator>
DoorwayCounts doorwaySeenEdgeOn(double behind_surface_m) {
  const double t = 0.2;
  std::vector<SceneObject> o;
  o.push_back(test::boxObject("floor", SemanticClass::kFloor, Vec3d(0, -7, -t), Vec3d(7, 5, 0)));
  o.push_back(test::boxObject("ceiling", SemanticClass::kCeiling, Vec3d(0, -7, 2.6), Vec3d(7, 5, 2.6 + t)));
  o.push_back(test::boxObject("corridor_west", SemanticClass::kWall, Vec3d(1.0, -7, 0), Vec3d(1.12, 5, 2.6)));
  o.push_back(test::boxObject("wall_south", SemanticClass::kWall, Vec3d(3.0, -7, 0), Vec3d(3.12, 0, 2.6)));
  o.push_back(test::boxObject("wall_north", SemanticClass::kWall, Vec3d(3.0, 0.9, 0), Vec3d(3.12, 5, 2.6)));
  o.push_back(test::boxObject("room_east", SemanticClass::kWall, Vec3d(6.0, -7, 0), Vec3d(6.12, 5, 2.6)));
  o.push_back(test::boxObject("end_south", SemanticClass::kWall, Vec3d(0, -7.12, 0), Vec3d(7, -7, 2.6)));
  o.push_back(test::boxObject("end_north", SemanticClass::kWall, Vec3d(0, 5, 0), Vec3d(7, 5.12, 2.6)));
  const Scene scene = test::sceneOf("doorway", o, Vec3d(-0.5, -7.5, -0.5), Vec3d(7.5, 5.5, 3.5));
  const RgbdCameraConfig cc = cameraConfig(320, 240);
  const RgbdCamera camera(scene, cc);
  TsdfIntegratorConfig ic;
  ic.behind_surface_m = behind_surface_m;
  const Integrator integrator(ic, cc.intrinsics);
  TsdfMap map{TsdfMapConfig{}};
  auto pose = [](double x, double y, double yaw) {
    Transform T_W_B = Transform::Identity();
    T_W_B.translation() = Vec3d(x, y, 1.2);
    T_W_B.linear() = Eigen::AngleAxisd(yaw, Vec3d::UnitZ()).toRotationMatrix();
    return T_W_B * defaultCameraMount();
  };
  std::vector<Transform> poses = {pose(1.6, 0.45, 0.0)};
  for (double y = -5.5; y <= -2.0; y += 0.5) poses.push_back(pose(2.5, y, M_PI / 2));
  for (size_t i = 0; i < poses.size(); ++i) integrator.integrate(camera.render(poses[i], 0, i), &map);
  // The passage a 0.25 m sphere needs through the doorway's middle.
  DoorwayCounts n;
  for (double x = 2.85; x <= 3.3; x += kV) {
    for (double y = 0.2; y <= 0.7; y += kV) {
      for (double z = 0.6; z <= 1.8; z += kV) {
        const VoxelState s = map.state(voxelIndexOf(Vec3d(x, y, z), kV));
        n.occupied += s == VoxelState::kOccupied;
        n.free += s == VoxelState::kFree;
        n.unknown += s == VoxelState::kUnknown;
      }
    }
  }
  return n;
}

TEST(TsdfIntegrator, TheBehindSurfaceLimitKeepsADoorwaySeenEdgeOnOpen) {
  for (int reference = 0; reference < 2; ++reference) {
    SCOPED_TRACE(reference ? "raycast" : "projective");
    auto run = [&](double behind) {
      return reference ? doorwaySeenEdgeOn<RaycastTsdfIntegrator>(behind)
                       : doorwaySeenEdgeOn<ProjectiveTsdfIntegrator>(behind);
    };
    const DoorwayCounts limited = run(TsdfIntegratorConfig{}.behind_surface_m);
    const DoorwayCounts truncation_only = run(0.0);
    EXPECT_EQ(limited.occupied, 0) << limited.free << " free, " << limited.unknown << " unknown";
    EXPECT_EQ(limited.unknown, 0);
    EXPECT_GT(truncation_only.occupied, 20) << "the failure the limit removes";
    std::printf("%s: doorway passage occupied/free/unknown %d/%d/%d (limit), %d/%d/%d (truncation only)\n",
                reference ? "raycast" : "projective", limited.occupied, limited.free,
                limited.unknown, truncation_only.occupied, truncation_only.free,
                truncation_only.unknown);
  }
}

// The desk of large_flat 102 seed 3 (session 24): a 3.4 cm top, z in [0.706, 0.74], between
// the voxel centres at 0.68 and 0.76 (both in free space, 2.6 and 2 cm from it), its front edge
// 3 mm past the centres of the cubes it lies in, in the analytic room.
struct ThinDesk {
  Vec3d lo{2.0, 2.523, 0.706}, hi{3.4, 3.29, 0.74};
  bool cubeMeetsDesk(const Vec3i& v) const {
    const Vec3d c0 = v.cast<double>() * kV, c1 = c0 + Vec3d::Constant(kV);
    return (c0.array() < hi.array()).all() && (c1.array() > lo.array()).all();
  }
  // Within 1 mm of the desk or of a face of the room: where a noise-free point can fall.
  bool cubeMeetsASurface(const Vec3i& v, const AnalyticRoom& room) const {
    const Vec3d c0 = v.cast<double>() * kV - Vec3d::Constant(1e-3);
    const Vec3d c1 = c0 + Vec3d::Constant(kV + 2e-3);
    if ((c0.array() < hi.array()).all() && (c1.array() > lo.array()).all()) return true;
    for (int a = 0; a < 3; ++a) {
      if ((c0[a] <= room.lo[a] && c1[a] >= room.lo[a]) || (c0[a] <= room.hi[a] && c1[a] >= room.hi[a])) {
        return true;
      }
    }
    return false;
  }
};

TEST(TsdfMap, WithHitOccupancyADeskTopThinnerThanAVoxelSeenFromItsOwnHeightStaysOccupied) {
  AnalyticRoom room;
  room.with_pillar = room.with_ball = false;
  const ThinDesk desk;
  std::vector<SceneObject> objects = room.scene().objects;
  objects.push_back(test::boxObject("desk", SemanticClass::kFurniture, desk.lo, desk.hi));
  const Scene scene = test::sceneOf("thin_desk", objects, Vec3d(-0.5, -0.5, -0.5), Vec3d(6.5, 5.5, 3.5));
  const RgbdCameraConfig cc = cameraConfig(320, 240);
  const RgbdCamera camera(scene, cc);
  TsdfMapConfig hit_config;
  hit_config.hit_occupancy = true;
  TsdfMap plain{TsdfMapConfig{}}, hit{hit_config};
  const ProjectiveTsdfIntegrator integrator(TsdfIntegratorConfig{}, cc.intrinsics);
  Rng rng(24);
  // Facing the front edge (+y) from 1.5-2.3 m before it at the regime's low flight heights,
  // 0.5-0.9 m: from there the front face is a pixel or two tall, and the rays through both cube
  // centres pass over or under the top (the views that carved the desk on large_flat 102).
  for (int i = 0; i < 24; ++i) {
    const Vec3d p(rng.uniform(1.8, 3.6), rng.uniform(0.2, 1.0), rng.uniform(0.5, 0.9));
    Transform T_W_B = Transform::Identity();
    T_W_B.translation() = p;
    T_W_B.linear() = Eigen::AngleAxisd(rng.uniform(M_PI / 2 - 0.4, M_PI / 2 + 0.4), Vec3d::UnitZ())
                         .toRotationMatrix();
    const RgbdFrame f = camera.render(T_W_B * defaultCameraMount(), 0, size_t(i));
    integrator.integrate(f, &plain);
    integrator.integrate(f, &hit);
  }
  // Columns along the front edge: open if neither of the two cubes the top passes through,
  // [0.64, 0.72) and [0.72, 0.80), is OCCUPIED.
  int columns = 0, plain_open = 0, hit_open = 0;
  const int y = int(std::floor(desk.lo.y() / kV));
  for (int x = int(std::ceil(desk.lo.x() / kV)); x < int(std::floor(desk.hi.x() / kV)); ++x) {
    ++columns;
    auto open = [&](const TsdfMap& m) {
      return m.state(Vec3i(x, y, 8)) != VoxelState::kOccupied &&
             m.state(Vec3i(x, y, 9)) != VoxelState::kOccupied;
    };
    plain_open += open(plain);
    hit_open += open(hit);
  }
  EXPECT_EQ(hit_open, 0) << "of " << columns << " columns along the front edge";
  EXPECT_GT(plain_open, columns / 2) << "the failure the rule removes: " << plain_open << " of "
                                     << columns << " columns carved free";
  // Without noise every cube the rule adds holds a surface: it thickens nothing.
  int added = 0;
  for (const Vec3i& bi : hit.layer().sortedBlockIndices()) {
    for (int l = 0; l < kVoxelsPerBlock; ++l) {
      const Vec3i v = voxelOfLocal(bi, l);
      if (hit.state(v) != VoxelState::kOccupied || plain.state(v) == VoxelState::kOccupied) continue;
      ++added;
      EXPECT_TRUE(desk.cubeMeetsASurface(v, room)) << v.transpose();
    }
  }
  EXPECT_GT(added, 0);
  int desk_cubes_free = 0, desk_cubes_seen = 0;
  for (const Vec3i& bi : plain.layer().sortedBlockIndices()) {
    for (int l = 0; l < kVoxelsPerBlock; ++l) {
      const Vec3i v = voxelOfLocal(bi, l);
      if (!desk.cubeMeetsDesk(v) || plain.state(v) == VoxelState::kUnknown) continue;
      ++desk_cubes_seen;
      desk_cubes_free += hit.state(v) == VoxelState::kFree;
    }
  }
  // The top's interior stays FREE where no point fell (rays pass over it): the rule closes the
  // edge the camera saw, it does not reconstruct the top.
  std::printf("thin desk: front-edge columns open %d (plain) / %d (hits) of %d; desk cubes free "
              "with hits %d of %d seen; cubes the rule adds %d\n",
              plain_open, hit_open, columns, desk_cubes_free, desk_cubes_seen, added);
}

TsdfMap smallMap() { return integratedRoom(6, 2); }

TEST(MapSerialization, RoundTripsBitExactlyAndRejectsDamage) {
  const TsdfMap map = smallMap();
  const std::string bytes = serializeTsdfMap(map);
  const TsdfMap back = deserializeTsdfMap(bytes);
  EXPECT_EQ(serializeTsdfMap(back), bytes);
  EXPECT_EQ(back.layer().numBlocks(), map.layer().numBlocks());
  auto error = [](const std::string& b) {
    try {
      deserializeTsdfMap(b);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  EXPECT_NE(error(flipped).find("checksum"), std::string::npos);
  EXPECT_NE(error(bytes.substr(0, bytes.size() - 100)), "");
  EXPECT_NE(error(bytes.substr(0, 10)), "");
  EXPECT_NE(error("not a map at all"), "");
  std::string version = bytes;
  version[8] = 9;
  EXPECT_NE(error(version).find("version 9"), std::string::npos);
}

TEST(MeshExtraction, SurfaceLiesOnTheAnalyticSurfaceAndFacesFreeSpace) {
  const AnalyticRoom room;
  const TsdfMap map = smallMap();
  const ColoredTriangleMesh mesh = extractSurfaceMesh(map);
  ASSERT_GT(mesh.triangles.size(), 1000u);
  double sum2 = 0;
  int facing = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                c = mesh.vertices[t[2]].cast<double>();
    const Vec3d centroid = (a + b + c) / 3.0;
    sum2 += room.sdf(centroid) * room.sdf(centroid);
    const Vec3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    facing += room.sdf(centroid + 0.05 * n.normalized()) > room.sdf(centroid - 0.05 * n.normalized());
  }
  EXPECT_LT(std::sqrt(sum2 / mesh.triangles.size()), 0.5 * kV);
  std::printf("surface RMSE %.4f m over %zu triangles\n", std::sqrt(sum2 / mesh.triangles.size()),
              mesh.triangles.size());
  EXPECT_GT(double(facing) / mesh.triangles.size(), 0.95);
}

TEST(TraverseCells, VisitsTheCellsADenseSamplingFinds) {
  Rng rng(4);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3d a(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    const Vec3d b = a + Vec3d(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    std::vector<Vec3i> visited;
    traverseCells(a, b, kV, [&](const Vec3i& c) {
      visited.push_back(c);
      return true;
    });
    std::vector<Vec3i> sampled;
    const int steps = 20000;
    for (int k = 0; k <= steps; ++k) {
      const Vec3i c = voxelIndexOf(a + (b - a) * (double(k) / steps), kV);
      if (sampled.empty() || sampled.back() != c) sampled.push_back(c);
    }
    // Dense sampling can skip a cell the segment only grazes; every sampled cell is visited in
    // the same order, and visited cells are 6-connected.
    size_t j = 0;
    for (const Vec3i& c : sampled) {
      while (j < visited.size() && visited[j] != c) ++j;
      ASSERT_LT(j, visited.size()) << "trial " << trial;
    }
    for (size_t k = 1; k < visited.size(); ++k) {
      ASSERT_EQ((visited[k] - visited[k - 1]).cwiseAbs().sum(), 1);
    }
    EXPECT_EQ(visited.front(), voxelIndexOf(a, kV));
    EXPECT_EQ(visited.back(), voxelIndexOf(b, kV));
  }
}

}  // namespace
}  // namespace foresight
