#pragma once
/// The one global voxel grid shared by the measured map, the predicted map and ground truth
/// (DESIGN.md §3): voxel index = floor(p / voxel_size), voxel i covers [i v, (i + 1) v).
#include <cmath>

#include "foresight/common/types.h"

namespace foresight {

inline constexpr double kDefaultVoxelSizeM = 0.08;

inline Vec3i voxelIndexOf(const Vec3d& p_W, double voxel_size_m) {
  return Vec3i(int(std::floor(p_W.x() / voxel_size_m)), int(std::floor(p_W.y() / voxel_size_m)),
               int(std::floor(p_W.z() / voxel_size_m)));
}

inline Vec3d voxelCenter(const Vec3i& index, double voxel_size_m) {
  return (index.cast<double>() + Vec3d::Constant(0.5)) * voxel_size_m;
}

/// A dense box of voxels [origin, origin + dims) on the global grid.
struct VoxelBox {
  Vec3i origin = Vec3i::Zero();
  Vec3i dims = Vec3i::Zero();

  int64_t count() const { return int64_t(dims.x()) * dims.y() * dims.z(); }
  bool contains(const Vec3i& i) const {
    const Vec3i r = i - origin;
    return (r.array() >= 0).all() && (r.array() < dims.array()).all();
  }
  /// Linear index, x fastest.
  int64_t linear(const Vec3i& i) const {
    const Vec3i r = i - origin;
    return (int64_t(r.z()) * dims.y() + r.y()) * dims.x() + r.x();
  }
  Vec3i fromLinear(int64_t l) const {
    const int x = int(l % dims.x());
    const int64_t yz = l / dims.x();
    return origin + Vec3i(x, int(yz % dims.y()), int(yz / dims.y()));
  }
  /// Smallest box of voxels that covers `box_W` (voxels touching its boundary included).
  static VoxelBox covering(const Aabb& box_W, double voxel_size_m) {
    VoxelBox b;
    b.origin = voxelIndexOf(box_W.min, voxel_size_m);
    const Vec3i hi = voxelIndexOf(box_W.max, voxel_size_m);
    b.dims = hi - b.origin + Vec3i::Ones();
    return b;
  }
};

}  // namespace foresight
