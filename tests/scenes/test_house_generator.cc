// The procedural houses: bit-identical per seed, and valid over many seeds of every preset —
// reachable rooms, start clearance, no furniture through walls, in doorways or in each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <set>
#include <string>

#include "foresight/scenes/ground_truth.h"
#include "foresight/scenes/house_generator.h"

namespace foresight {
namespace {

// 50 seeds per preset in the regular build; the sanitizer build (30x slower here) checks memory
// and undefined behaviour on a few, since the seeds' coverage is the regular build's job.
#ifdef FORESIGHT_SANITIZED
constexpr int kSeedsPerPreset = 4;
constexpr int kLargeFlatSeeds = 1;
#else
constexpr int kSeedsPerPreset = 50;
constexpr int kLargeFlatSeeds = 12;  // ~6x the voxels of a house each
#endif

bool isStructure(const SceneObject& o) {
  return o.semantic_class == SemanticClass::kWall || o.semantic_class == SemanticClass::kFloor ||
         o.semantic_class == SemanticClass::kCeiling || o.semantic_class == SemanticClass::kWindow;
}

double distanceToBox(const Vec3d& p, const Aabb& b) {
  return (p - p.cwiseMax(b.min).cwiseMin(b.max)).norm();
}

// Free voxels whose whole (2r+1)^3 neighbourhood is free: space the vehicle's centre can take
// with a clearance of r voxels (Chebyshev), computed by separable sliding windows.
std::vector<uint8_t> erodedFree(const VoxelOccupancy& occ, int r) {
  const Vec3i d = occ.box.dims;
  std::vector<uint8_t> blocked(occ.occupied);
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<uint8_t> next(blocked.size(), 0);
    for (int64_t l = 0; l < occ.box.count(); ++l) {
      const Vec3i i = occ.box.fromLinear(l) - occ.box.origin;
      uint8_t any = 0;
      for (int k = -r; k <= r && !any; ++k) {
        Vec3i j = i;
        j[axis] += k;
        if (j[axis] < 0 || j[axis] >= d[axis]) {
          any = 1;
          break;
        }
        any = blocked[occ.box.linear(j + occ.box.origin)];
      }
      next[l] = any;
    }
    blocked.swap(next);
  }
  for (auto& b : blocked) b = !b;
  return blocked;
}

std::vector<uint8_t> reach(const VoxelOccupancy& occ, const std::vector<uint8_t>& free,
                           const Vec3i& start) {
  std::vector<uint8_t> seen(free.size(), 0);
  if (!occ.box.contains(start) || !free[occ.box.linear(start)]) return seen;
  std::deque<int64_t> q{occ.box.linear(start)};
  seen[q.front()] = 1;
  while (!q.empty()) {
    const Vec3i i = occ.box.fromLinear(q.front());
    q.pop_front();
    for (int k = 0; k < 3; ++k) {
      for (int s : {-1, 1}) {
        const Vec3i j = i + s * Vec3i::Unit(k);
        if (!occ.box.contains(j)) continue;
        const int64_t l = occ.box.linear(j);
        if (free[l] && !seen[l]) {
          seen[l] = 1;
          q.push_back(l);
        }
      }
    }
  }
  return seen;
}

void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const auto& x = a.objects[i];
    const auto& y = b.objects[i];
    ASSERT_EQ(x.name, y.name);
    ASSERT_EQ(x.semantic_class, y.semantic_class);
    ASSERT_TRUE(x.color == y.color);
    ASSERT_EQ(x.mesh.vertices.size(), y.mesh.vertices.size());
    ASSERT_EQ(0, std::memcmp(x.mesh.vertices.data(), y.mesh.vertices.data(),
                             x.mesh.vertices.size() * sizeof(Vec3f)));
    ASSERT_EQ(x.mesh.triangles, y.mesh.triangles);
  }
  ASSERT_EQ(a.T_W_start.matrix(), b.T_W_start.matrix());
  ASSERT_EQ(a.bounds.min, b.bounds.min);
  ASSERT_EQ(a.bounds.max, b.bounds.max);
}

class HouseGeneratorTest : public ::testing::TestWithParam<HousePreset> {};

TEST_P(HouseGeneratorTest, SameSeedIsBitIdenticalAndSeedsDiffer) {
  HouseGeneratorConfig c;
  c.preset = GetParam();
  const Scene a = generateHouse(c, 17), b = generateHouse(c, 17), other = generateHouse(c, 18);
  expectSameScene(a, b);
  EXPECT_NE(a.triangleCount() * 1000 + a.objects.size(),
            other.triangleCount() * 1000 + other.objects.size());
}

TEST_P(HouseGeneratorTest, ValidOverManySeeds) {
  HouseGeneratorConfig c;
  c.preset = GetParam();
  const double clearance_voxels = 3;  // 0.24 m: the thesis vehicle radius plus margin
  const int seeds = c.preset == HousePreset::kLargeFlat ? kLargeFlatSeeds : kSeedsPerPreset;
  for (uint64_t seed = 1; seed <= uint64_t(seeds); ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = generateHouse(c, seed);
    ASSERT_NO_THROW(s.validate());
    ASSERT_GE(s.rooms.size(), c.preset == HousePreset::kLargeFlat ? 12u : 4u);
    const Vec3d start = s.T_W_start.translation();
    std::vector<const SceneObject*> furniture, supported;
    for (const auto& o : s.objects) {
      if (isStructure(o)) continue;
      const Aabb b = o.mesh.bounds();
      // Start clearance (the object's box is a conservative stand-in for its surface).
      ASSERT_GE(distanceToBox(start, b), c.start_clearance_m) << o.name;
      // Inside one room's interior: never through a wall.
      bool inside = false;
      for (const auto& r : s.rooms) {
        inside |= (b.min.array() >= r.interior.min.array() - 1e-5).all() &&
                  (b.max.array() <= r.interior.max.array() + 1e-5).all();
      }
      ASSERT_TRUE(inside) << o.name << " leaves its room";
      // Door openings and 0.5 m on both sides of them stay clear.
      for (const auto& d : s.doors) {
        Aabb zone = d.opening;
        const int normal = d.opening.size().x() < d.opening.size().y() ? 0 : 1;
        zone.min[normal] -= 0.5;
        zone.max[normal] += 0.5;
        ASSERT_FALSE(zone.overlaps(b, 1e-6)) << o.name << " stands in a doorway";
      }
      (b.min.z() > 0.01 ? supported : furniture).push_back(&o);
    }
    for (size_t i = 0; i < furniture.size(); ++i) {
      for (size_t j = i + 1; j < furniture.size(); ++j) {
        ASSERT_FALSE(furniture[i]->mesh.bounds().overlaps(furniture[j]->mesh.bounds(), 1e-6))
            << furniture[i]->name << " intersects " << furniture[j]->name;
      }
    }
    for (size_t i = 0; i < supported.size(); ++i) {
      for (size_t j = i + 1; j < supported.size(); ++j) {
        ASSERT_FALSE(supported[i]->mesh.bounds().overlaps(supported[j]->mesh.bounds(), 1e-6))
            << supported[i]->name << " intersects " << supported[j]->name;
      }
    }
    for (const auto& d : s.doors) {
      ASSERT_GE(std::max(d.opening.size().x(), d.opening.size().y()), 0.8 - 1e-9);
      ASSERT_GE(d.opening.size().z(), 1.9);
    }
    // Every room is reached from the start by the vehicle with its clearance.
    const GroundTruth gt = computeGroundTruth(s, GroundTruthConfig{});
    // The flood fill stays inside the house: every explorable free voxel touches a room's
    // interior or a doorway.
    std::vector<Aabb> inside;
    for (const auto& r : s.rooms) inside.push_back(r.interior);
    for (const auto& d : s.doors) inside.push_back(d.opening);
    const double v = gt.occupancy.voxel_size_m;
    for (int64_t l = 0; l < gt.occupancy.box.count(); ++l) {
      if (gt.explorable[l] != Explorable::kFree) continue;
      const Vec3d p = voxelCenter(gt.occupancy.box.fromLinear(l), v);
      bool ok = false;
      for (const auto& b : inside) ok = ok || distanceToBox(p, b) < v;
      ASSERT_TRUE(ok) << "explorable free voxel outside the house at " << p.transpose();
    }
    const auto free = erodedFree(gt.occupancy, int(clearance_voxels));
    const auto seen = reach(gt.occupancy, free, voxelIndexOf(start, gt.occupancy.voxel_size_m));
    for (const auto& r : s.rooms) {
      const VoxelBox rb = VoxelBox::covering(r.interior, gt.occupancy.voxel_size_m);
      bool reached = false, explorable = false;
      for (int64_t l = 0; l < rb.count() && !reached; ++l) {
        const Vec3i i = rb.fromLinear(l);
        if (!gt.occupancy.box.contains(i)) continue;
        reached |= seen[gt.occupancy.box.linear(i)] != 0;
        explorable |= gt.explorableAt(i) == Explorable::kFree;
      }
      ASSERT_TRUE(reached) << r.name << " is not reachable with clearance";
      ASSERT_TRUE(explorable) << r.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, HouseGeneratorTest,
                         ::testing::Values(HousePreset::kApartment, HousePreset::kHouse,
                                           HousePreset::kOffice, HousePreset::kLargeFlat),
                         [](const auto& p) { return std::string(housePresetName(p.param)); });

TEST(HouseGeneratorConfig, RejectsOutOfRangeValuesByName) {
  HouseGeneratorConfig c;
  c.door_width_m = 0.6;
  try {
    c.validate("scene");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scene.door_width_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0.8, 1.4]"), std::string::npos) << e.what();
  }
  c = HouseGeneratorConfig{};
  c.size_scale = std::nan("");
  EXPECT_THROW(c.validate("scene"), std::invalid_argument);
}

// The thesis-scale testbed: SC-Explorer's Large Flat is 30 x 20 m. Over seeds: at least 550 m²
// of plan, 12+ rooms, more than one corridor, topologies that differ, rooms reached only through
// another room, and open-plan passages without a door.
TEST(LargeFlat, IsThesisScaleWithTopologyThatVariesWithTheSeed) {
  HouseGeneratorConfig c;
  c.preset = HousePreset::kLargeFlat;
  std::set<std::string> corridor_sets;
  int through_rooms = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = generateHouse(c, seed);
    const Vec3d plan = s.bounds.size();
    EXPECT_GE((plan.x() - 0.4) * (plan.y() - 0.4), 550.0);
    EXPECT_GE(s.rooms.size(), 12u);
    std::string corridors;
    std::vector<bool> hallway;
    for (const auto& r : s.rooms) {
      hallway.push_back(r.type == RoomType::kHallway);
      if (hallway.back()) corridors += r.name + " ";
    }
    EXPECT_GE(std::count(hallway.begin(), hallway.end(), true), 2);
    corridor_sets.insert(corridors);
    // A room none of whose doors leads to a corridor or the open plan (rooms 0-2) is reached
    // only through another room.
    for (size_t i = 3; i < s.rooms.size(); ++i) {
      if (hallway[i]) continue;
      bool direct = false;
      for (const auto& d : s.doors) {
        const int other = d.room_a == int(i) ? d.room_b : d.room_b == int(i) ? d.room_a : -1;
        direct |= other >= 0 && (hallway[size_t(other)] || other < 3);
      }
      through_rooms += !direct;
    }
    int sofas = 0, big_furniture = 0;
    for (const auto& o : s.objects) {
      sofas += o.semantic_class == SemanticClass::kSofa;
      big_furniture += o.semantic_class == SemanticClass::kFurniture && o.mesh.bounds().size().z() > 1.5;
    }
    EXPECT_GE(sofas, 2);          // back to back in the living room, and others
    EXPECT_GE(big_furniture, 4);  // wardrobes, shelving, cupboards occlude above flight height
  }
  EXPECT_GE(corridor_sets.size(), 2u) << "every seed had the same corridors";
  EXPECT_GT(through_rooms, 0);
}

}  // namespace
}  // namespace foresight
