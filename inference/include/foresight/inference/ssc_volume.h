#pragma once
/// The scene-completion volume (DESIGN.md §9): where the network's 240×144×240 input grid and its
/// 60×36×60 output grid sit in the world.
///
/// Axis convention (one for the TSDF, the pixel index and the labels, as the weights expect):
/// tensor axis 0 ("a", 240) and axis 2 ("c", 240) are horizontal, axis 1 ("b", 144) is world up.
/// Each tensor axis runs along one world axis, in + or − direction, so a volume is its origin
/// (the world point where all three volume coordinates are 0) plus a signed permutation. The
/// NYU/SSCNet data use a = +y_W, b = +z_W, c = +x_W; Foresight turns a to the camera heading
/// (c = a × up, the camera's right).
///
/// Index orders: the flipped TSDF and all coarse volumes are stored in tensor order [a][b][c]
/// (c fastest); the pixel→voxel index uses the reference's flat order c·240·144 + b·240 + a.
#include <array>
#include <cstdint>
#include <string>

#include "foresight/common/types.h"

namespace foresight {

inline constexpr std::array<int, 3> kSscFineDims = {240, 144, 240};
inline constexpr int kSscScale = 4;
inline constexpr std::array<int, 3> kSscCoarseDims = {60, 36, 60};
inline constexpr int64_t kSscFineCount = 240LL * 144 * 240;
inline constexpr int64_t kSscCoarseCount = 60LL * 36 * 60;

class SscVolume {
 public:
  /// `world_axis[n]` ∈ {0,1,2} and `sign[n]` ∈ {−1,+1} give the world direction of tensor axis n;
  /// axis 1 must be +z (the network's height axis). Throws std::invalid_argument otherwise.
  SscVolume(const Vec3d& origin_W, const std::array<int, 3>& world_axis,
            const std::array<int, 3>& sign, double fine_voxel_m);

  /// The reference frame of the NYU data: a = +y, b = +z, c = +x, 0.02 m voxels.
  static SscVolume nyuConvention(const Vec3d& origin_W);

  const Vec3d& origin_W() const { return origin_W_; }
  int worldAxis(int n) const { return world_axis_[size_t(n)]; }
  int sign(int n) const { return sign_[size_t(n)]; }
  double fineVoxelM() const { return fine_voxel_m_; }
  double coarseVoxelM() const { return fine_voxel_m_ * kSscScale; }

  /// Volume coordinates (metres along tensor axes a, b, c) of a world point, and back. Exact:
  /// only subtractions and sign flips, so the reference's floor((p − o) / v) is reproduced.
  Vec3d toVolume(const Vec3d& p_W) const {
    Vec3d q;
    for (int n = 0; n < 3; ++n) {
      const int w = world_axis_[size_t(n)];
      const double d = p_W[w] - origin_W_[w];
      q[n] = sign_[size_t(n)] > 0 ? d : -d;
    }
    return q;
  }
  Vec3d toWorld(const Vec3d& q) const {
    Vec3d p;
    for (int n = 0; n < 3; ++n) {
      const int w = world_axis_[size_t(n)];
      p[w] = sign_[size_t(n)] > 0 ? origin_W_[w] + q[n] : origin_W_[w] - q[n];
    }
    return p;
  }
  /// World direction of tensor axis n.
  Vec3d axisDirection_W(int n) const {
    Vec3d d = Vec3d::Zero();
    d[world_axis_[size_t(n)]] = sign_[size_t(n)];
    return d;
  }

  /// The fine voxel (a, b, c) that contains `p_W`; false if it lies outside the volume.
  bool fineVoxelOf(const Vec3d& p_W, Vec3i* fine) const;

  /// True if the origin lies on a corner of the global grid of `map_voxel_m` and the coarse
  /// voxel equals the map voxel, so every output voxel is exactly one map voxel.
  bool alignedTo(double map_voxel_m) const;
  /// The global map voxel that coarse voxel (i, j, k) covers. Requires alignedTo(coarse size).
  Vec3i mapVoxelOf(const Vec3i& coarse) const;
  /// Centre of coarse voxel (i, j, k) in the world.
  Vec3d coarseCenter_W(const Vec3i& coarse) const {
    return toWorld((coarse.cast<double>() + Vec3d::Constant(0.5)) * coarseVoxelM());
  }

  static int64_t fineTensorIndex(int a, int b, int c) {
    return (int64_t(a) * kSscFineDims[1] + b) * kSscFineDims[2] + c;
  }
  static int64_t finePositionIndex(int a, int b, int c) {
    return (int64_t(c) * kSscFineDims[1] + b) * kSscFineDims[0] + a;
  }
  static int64_t coarseIndex(int i, int j, int k) {
    return (int64_t(i) * kSscCoarseDims[1] + j) * kSscCoarseDims[2] + k;
  }
  static Vec3i coarseFromIndex(int64_t l) {
    const int k = int(l % kSscCoarseDims[2]);
    const int64_t ij = l / kSscCoarseDims[2];
    return Vec3i(int(ij / kSscCoarseDims[1]), int(ij % kSscCoarseDims[1]), k);
  }

 private:
  Vec3d origin_W_;
  std::array<int, 3> world_axis_;
  std::array<int, 3> sign_;
  double fine_voxel_m_;
};

/// Foresight's placement rule (DESIGN.md §9, documented in full in placeSscVolume):
struct SscPlacementConfig {
  /// Distance from the camera to the near face of the volume along the heading axis a. The
  /// volume is 60 map voxels deep, so the far face is 4.8 m further.
  double forward_offset_m = 0.0;
  /// Shift of the volume's lateral centre from the camera along c (the camera's right).
  double lateral_offset_m = 0.0;
  /// Map voxels of the volume below the floor plane z = 0 (the network saw the floor in its
  /// lowest slices).
  int floor_voxels_below = 1;

  void validate(const std::string& prefix) const;
};

/// Places the volume for a camera pose on the global grid of `map_voxel_m` (= the coarse voxel;
/// the fine voxel is a quarter of it):
///  1. heading: the optical axis projected on the horizontal plane (the image's up direction if
///     the camera looks straight down or up), turned to the nearest multiple of 90°; axis a runs
///     along it, b is +z, c = a × z (the camera's right);
///  2. along a, the near face sits `forward_offset_m` ahead of the camera; along c the camera is
///     in the middle (plus `lateral_offset_m`); the bottom is `floor_voxels_below` map voxels
///     below z = 0;
///  3. each face is rounded to the nearest map-voxel boundary, so output voxels are map voxels.
SscVolume placeSscVolume(const Transform& T_W_C, const SscPlacementConfig& config,
                         double map_voxel_m);

}  // namespace foresight
