#pragma once
/// Ground truth of a scene on the global map grid (DESIGN.md §7).
#include <cstdint>
#include <vector>

#include "foresight/common/voxel_grid.h"
#include "foresight/scenes/scene.h"

namespace foresight {

struct GroundTruthConfig {
  double voxel_size_m = kDefaultVoxelSizeM;
  void validate(const std::string& prefix) const;
};

/// Dense occupancy of a box of voxels. A voxel is occupied if a closed object overlaps its cube
/// with positive volume (exact triangle-box tests with a 10 µm tolerance for float vertices, so
/// a grid-aligned 0.32 m box occupies exactly 4 voxels per axis), or if the surface of an open
/// object touches its cube (an open surface lying exactly on a voxel boundary occupies both
/// neighbours).
struct VoxelOccupancy {
  VoxelBox box;
  double voxel_size_m = kDefaultVoxelSizeM;
  std::vector<uint8_t> occupied;  ///< 0/1 per voxel, VoxelBox::linear order
  std::vector<uint8_t> label;     ///< SemanticClass per voxel, kEmpty where free

  bool isOccupied(const Vec3i& i) const { return box.contains(i) && occupied[box.linear(i)]; }
};

/// Voxelises every object of `scene` inside the voxels covering `scene.bounds`. Where objects
/// share a voxel, the one listed later in the scene wins the label (generated scenes list
/// structure first, then furniture, then small objects on it).
/// Throws std::invalid_argument naming the scene when its box, or an object's, needs more than
/// kMaxGroundTruthVoxels voxels (a documented limit: ~2 bytes each).
VoxelOccupancy voxelizeScene(const Scene& scene, double voxel_size_m);
inline constexpr int64_t kMaxGroundTruthVoxels = 400'000'000;

enum class Explorable : uint8_t { kNo = 0, kFree = 1, kOccupied = 2 };

struct GroundTruthCounts {
  int64_t voxels = 0;             ///< voxels in the scene box
  int64_t occupied = 0;           ///< occupied voxels in the box
  int64_t explorable_free = 0;
  int64_t explorable_occupied = 0;
  int64_t explorable() const { return explorable_free + explorable_occupied; }
};

/// Explorable space: 6-connected flood fill through free voxels from `start_W`, never leaving the
/// occupancy box; explorable occupied = occupied voxels 6-adjacent to explorable free voxels.
/// Throws std::invalid_argument if the start voxel is occupied or outside the box.
std::vector<Explorable> floodFillExplorable(const VoxelOccupancy& occupancy, const Vec3d& start_W);

/// Everything the evaluator needs about a scene.
struct GroundTruth {
  VoxelOccupancy occupancy;
  std::vector<Explorable> explorable;
  GroundTruthCounts counts;

  Explorable explorableAt(const Vec3i& i) const {
    return occupancy.box.contains(i) ? explorable[occupancy.box.linear(i)] : Explorable::kNo;
  }
  /// True if no occupied voxel (and no voxel outside the box) comes within `radius_m` of `p_W`
  /// (distance from the point to the voxel's cube).
  bool clearOfOccupied(const Vec3d& p_W, double radius_m) const;
  double voxelVolumeM3() const {
    return occupancy.voxel_size_m * occupancy.voxel_size_m * occupancy.voxel_size_m;
  }
};

GroundTruth computeGroundTruth(const Scene& scene, const GroundTruthConfig& config);

}  // namespace foresight
