// Ground truth on analytic scenes: exact voxel counts, solid fill, flood fill that never leaks.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scenes.h"
#include "foresight/common/random.h"
#include "foresight/scenes/ground_truth.h"
#include "foresight/scenes/primitives.h"
#include "test_paths.h"

namespace foresight {
namespace {

constexpr double kV = 0.08;

Aabb box(const Vec3d& lo, const Vec3d& hi) {
  Aabb b;
  b.min = lo;
  b.max = hi;
  return b;
}

Scene sceneOf(std::vector<SceneObject> objects, const Aabb& bounds) {
  Scene s;
  s.name = "analytic";
  s.objects = std::move(objects);
  s.bounds = bounds;
  return s;
}

SceneObject object(const std::string& name, TriangleMesh mesh, bool closed = true,
                   SemanticClass c = SemanticClass::kFurniture) {
  SceneObject o;
  o.name = name;
  o.mesh = std::move(mesh);
  o.closed = closed;
  o.semantic_class = c;
  return o;
}

int64_t countOccupied(const VoxelOccupancy& occ) {
  int64_t n = 0;
  for (uint8_t o : occ.occupied) n += o;
  return n;
}

// Voxels a box spanning [lo, hi] touches with positive volume along one axis.
int64_t span(double lo, double hi) {
  return int64_t(std::ceil(hi / kV - 1e-9)) - int64_t(std::floor(lo / kV + 1e-9));
}

TEST(Voxelize, GridAlignedBoxGivesExactCount) {
  const Aabb b = box(Vec3d(0.16, 0.08, 0.0), Vec3d(0.48, 0.40, 0.24));
  const auto occ = voxelizeScene(sceneOf({object("box", makeBox(b))}, box(Vec3d::Constant(-1), Vec3d::Constant(1))), kV);
  EXPECT_EQ(countOccupied(occ), 4 * 4 * 3);
  EXPECT_TRUE(occ.isOccupied(Vec3i(2, 1, 0)));
  EXPECT_TRUE(occ.isOccupied(Vec3i(5, 4, 2)));
  EXPECT_FALSE(occ.isOccupied(Vec3i(6, 4, 2))) << "a face on a voxel boundary occupies one side only";
  EXPECT_FALSE(occ.isOccupied(Vec3i(1, 1, 0)));
  EXPECT_EQ(occ.label[occ.box.linear(Vec3i(3, 2, 1))], uint8_t(SemanticClass::kFurniture));
}

TEST(Voxelize, ABoxTooLargeToVoxeliseIsRefusedBeforeItIsAllocated) {
  // 150 m cubes pass the scene's extent limit but need 2.7e10 voxels of 5 cm.
  const Aabb big = box(Vec3d::Zero(), Vec3d::Constant(150));
  std::string e = test::invalidArgumentMessage(
      [&] { voxelizeScene(sceneOf({object("box", makeBox(box(Vec3d::Zero(), Vec3d::Ones())))}, big), 0.05); });
  EXPECT_NE(e.find("scene 'analytic' bounds: needs 3001 x 3001 x 3001 ground-truth voxels"), std::string::npos) << e;
  e = test::invalidArgumentMessage([&] {
    voxelizeScene(sceneOf({object("slab", makeBox(big))}, box(Vec3d::Zero(), Vec3d::Ones())), 0.05);
  });
  EXPECT_NE(e.find("object 'slab': needs"), std::string::npos) << e;
}

TEST(Voxelize, RandomOffGridBoxesGiveExactSolidAndShellCounts) {
  Rng rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    Vec3d lo, hi;
    for (int k = 0; k < 3; ++k) {
      // Keep faces away from voxel boundaries so the expected count is unambiguous.
      auto offGrid = [&](double x) {
        const double f = x / kV - std::floor(x / kV);
        return (f < 0.01 || f > 0.99) ? x + 0.02 * kV : x;
      };
      lo[k] = offGrid(rng.uniform(-0.7, 0.3));
      hi[k] = offGrid(lo[k] + rng.uniform(0.05, 0.6));
    }
    const Aabb b = box(lo, hi);
    const Aabb bounds = box(Vec3d::Constant(-1.2), Vec3d::Constant(1.2));
    const int64_t nx = span(lo.x(), hi.x()), ny = span(lo.y(), hi.y()), nz = span(lo.z(), hi.z());
    const auto solid = voxelizeScene(sceneOf({object("b", makeBox(b), true)}, bounds), kV);
    EXPECT_EQ(countOccupied(solid), nx * ny * nz) << "trial " << trial;
    const auto shell = voxelizeScene(sceneOf({object("b", makeBox(b), false)}, bounds), kV);
    const int64_t inner = std::max<int64_t>(0, nx - 2) * std::max<int64_t>(0, ny - 2) *
                          std::max<int64_t>(0, nz - 2);
    EXPECT_EQ(countOccupied(shell), nx * ny * nz - inner) << "trial " << trial;
  }
}

// Reference: an oriented box and a voxel cube overlap iff no separating axis among the 15.
bool obbAabbOverlap(const Vec3d& c, const Mat3d& R, const Vec3d& h, const Vec3d& vc, double vh) {
  std::vector<Vec3d> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(Vec3d::Unit(i));
    axes.push_back(R.col(i));
    for (int j = 0; j < 3; ++j) axes.push_back(Vec3d::Unit(i).cross(R.col(j)));
  }
  const Vec3d d = c - vc;
  for (const Vec3d& a : axes) {
    if (a.squaredNorm() < 1e-12) continue;
    double ra = vh * (std::abs(a.x()) + std::abs(a.y()) + std::abs(a.z()));
    double rb = 0;
    for (int i = 0; i < 3; ++i) rb += h[i] * std::abs(a.dot(R.col(i)));
    if (std::abs(a.dot(d)) > ra + rb) return false;
  }
  return true;
}

TEST(Voxelize, RotatedSolidBoxMatchesSeparatingAxisReference) {
  Rng rng(9);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec3d c(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
    const Vec3d h(rng.uniform(0.1, 0.4), rng.uniform(0.1, 0.4), rng.uniform(0.1, 0.4));
    const double yaw = rng.uniform(0.1, 1.4);
    const Mat3d R = Eigen::AngleAxisd(yaw, Vec3d::UnitZ()).toRotationMatrix();
    const auto occ = voxelizeScene(
        sceneOf({object("obb", makeOrientedBox(c, h, yaw))}, box(Vec3d::Constant(-1), Vec3d::Constant(1))), kV);
    int64_t mismatches = 0, expected_count = 0;
    for (int64_t l = 0; l < occ.box.count(); ++l) {
      const Vec3i i = occ.box.fromLinear(l);
      // Shrink the reference cube by the voxeliser's 10 µm contact tolerance.
      const bool expected = obbAabbOverlap(c, R, h, voxelCenter(i, kV), 0.5 * kV - 1e-5);
      expected_count += expected;
      mismatches += expected != bool(occ.occupied[l]);
    }
    EXPECT_EQ(mismatches, 0) << "trial " << trial << " of " << expected_count << " voxels";
    EXPECT_GT(expected_count, 20);
  }
}

// A closed room of 0.16 m walls with a one-voxel-thick partition at x in [0.80, 0.88).
Scene partitionedRoom(bool with_door) {
  std::vector<SceneObject> objects;
  const double L = 2.0, H = 1.2, t = 0.16;
  objects.push_back(object("floor", makeBox(box(Vec3d(-t, -t, -t), Vec3d(L + t, L + t, 0)))));
  objects.push_back(object("ceiling", makeBox(box(Vec3d(-t, -t, H), Vec3d(L + t, L + t, H + t)))));
  objects.push_back(object("w0", makeBox(box(Vec3d(-t, -t, 0), Vec3d(0, L + t, H)))));
  objects.push_back(object("w1", makeBox(box(Vec3d(L, -t, 0), Vec3d(L + t, L + t, H)))));
  objects.push_back(object("w2", makeBox(box(Vec3d(0, -t, 0), Vec3d(L, 0, H)))));
  objects.push_back(object("w3", makeBox(box(Vec3d(0, L, 0), Vec3d(L, L + t, H)))));
  if (with_door) {  // one-voxel hole at y in [0.96, 1.04), z in [0.48, 0.56)
    objects.push_back(object("p0", makeBox(box(Vec3d(0.80, 0, 0), Vec3d(0.88, 0.96, H)))));
    objects.push_back(object("p1", makeBox(box(Vec3d(0.80, 1.04, 0), Vec3d(0.88, L, H)))));
    objects.push_back(object("p2", makeBox(box(Vec3d(0.80, 0.96, 0), Vec3d(0.88, 1.04, 0.48)))));
    objects.push_back(object("p3", makeBox(box(Vec3d(0.80, 0.96, 0.56), Vec3d(0.88, 1.04, H)))));
  } else {
    objects.push_back(object("p", makeBox(box(Vec3d(0.80, 0, 0), Vec3d(0.88, L, H)))));
  }
  Scene s = sceneOf(std::move(objects), box(Vec3d(-0.4, -0.4, -0.4), Vec3d(L + 0.4, L + 0.4, H + 0.4)));
  s.T_W_start.translation() = Vec3d(0.4, 1.0, 0.6);
  return s;
}

TEST(FloodFill, NeverLeaksThroughAOneVoxelWall) {
  const Scene s = partitionedRoom(false);
  const GroundTruth gt = computeGroundTruth(s, GroundTruthConfig{});
  const VoxelBox& b = gt.occupancy.box;
  int64_t left = 0;
  for (int64_t l = 0; l < b.count(); ++l) {
    const Vec3i i = b.fromLinear(l);
    if (gt.explorable[l] == Explorable::kFree) {
      ASSERT_LT(i.x(), 10) << "explorable free voxel beyond the partition at " << i.transpose();
      ASSERT_GE(i.x(), 0);
      ASSERT_GE(i.y(), 0);
      ASSERT_LT(i.y(), 25);
      ++left;
    }
  }
  // Left compartment: x in [0, 0.8) = 10 voxels, y 25 voxels, z 15 voxels, all free.
  EXPECT_EQ(left, 10 * 25 * 15);
  EXPECT_EQ(gt.counts.explorable_free, left);
}

TEST(FloodFill, PassesAOneVoxelHoleAndCountsBoundaryOccupied) {
  const Scene s = partitionedRoom(true);
  const GroundTruth gt = computeGroundTruth(s, GroundTruthConfig{});
  const VoxelBox& b = gt.occupancy.box;
  EXPECT_EQ(gt.counts.explorable_free, (25 - 1) * 25 * 15 + 1) << "both rooms plus the hole";
  // Explorable occupied = occupied voxels with a 6-neighbour in explorable free space.
  int64_t expected = 0;
  for (int64_t l = 0; l < b.count(); ++l) {
    if (!gt.occupancy.occupied[l]) continue;
    const Vec3i i = b.fromLinear(l);
    bool adjacent = false;
    for (int k = 0; k < 3; ++k) {
      for (int s2 : {-1, 1}) {
        const Vec3i j = i + s2 * Vec3i::Unit(k);
        adjacent |= b.contains(j) && gt.explorable[b.linear(j)] == Explorable::kFree;
      }
    }
    expected += adjacent;
    EXPECT_EQ(gt.explorable[l] == Explorable::kOccupied, adjacent);
  }
  EXPECT_EQ(gt.counts.explorable_occupied, expected);
}

TEST(FloodFill, DiagonalGapDoesNotConnectAndFillStaysInBox) {
  // Hand-built occupancy: a staircase wall whose voxels touch only along edges still separates
  // 6-connected space; the fill from an open box stops at the box boundary.
  VoxelOccupancy occ;
  occ.box.origin = Vec3i(0, 0, 0);
  occ.box.dims = Vec3i(8, 8, 1);
  occ.occupied.assign(64, 0);
  occ.label.assign(64, 0);
  for (int k = 0; k < 8; ++k) occ.occupied[occ.box.linear(Vec3i(k, 7 - k, 0))] = 1;
  const auto ex = floodFillExplorable(occ, voxelCenter(Vec3i(0, 0, 0), kV));
  int free = 0;
  for (int64_t l = 0; l < 64; ++l) free += ex[l] == Explorable::kFree;
  EXPECT_EQ(free, 28) << "voxels strictly below the anti-diagonal";
  EXPECT_THROW(floodFillExplorable(occ, voxelCenter(Vec3i(3, 4, 0), kV)), std::invalid_argument);
  EXPECT_THROW(floodFillExplorable(occ, Vec3d(5, 5, 5)), std::invalid_argument);
}

}  // namespace
}  // namespace foresight

namespace foresight {
namespace {

TEST(GroundTruth, ClearanceIsTheDistanceToTheNearestOccupiedCube) {
  // One grid-aligned box [0.8, 1.6]^3 in a 4 m cube of free space.
  const Scene scene = test::sceneOf(
      "box", {test::boxObject("b", SemanticClass::kFurniture, {0.8, 0.8, 0.8}, {1.6, 1.6, 1.6})},
      {0, 0, 0}, {4, 4, 4});
  Scene s = scene;
  s.T_W_start.translation() = Vec3d(3, 3, 3);
  const GroundTruth gt = computeGroundTruth(s, GroundTruthConfig{});
  // 0.3 m from the box face along x.
  EXPECT_TRUE(gt.clearOfOccupied({1.9, 1.2, 1.2}, 0.29));
  EXPECT_FALSE(gt.clearOfOccupied({1.9, 1.2, 1.2}, 0.31));
  // Diagonal from the corner (1.6, 1.6, 1.6): distance sqrt(3) * 0.2 = 0.346.
  EXPECT_TRUE(gt.clearOfOccupied({1.8, 1.8, 1.8}, 0.34));
  EXPECT_FALSE(gt.clearOfOccupied({1.8, 1.8, 1.8}, 0.35));
  // Near the edge of the scene box: outside counts as occupied.
  EXPECT_FALSE(gt.clearOfOccupied({3.9, 2.0, 2.0}, 0.2));
}

}  // namespace
}  // namespace foresight
