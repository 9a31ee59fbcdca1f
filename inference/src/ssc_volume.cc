#include "foresight/inference/ssc_volume.h"

#include <cmath>
#include <stdexcept>

#include "foresight/common/check.h"

namespace foresight {

SscVolume::SscVolume(const Vec3d& origin_W, const std::array<int, 3>& world_axis,
                     const std::array<int, 3>& sign, double fine_voxel_m)
    : origin_W_(origin_W), world_axis_(world_axis), sign_(sign), fine_voxel_m_(fine_voxel_m) {
  std::array<bool, 3> used = {false, false, false};
  for (int n = 0; n < 3; ++n) {
    const int w = world_axis[size_t(n)];
    if (w < 0 || w > 2 || used[size_t(w)]) {
      throw std::invalid_argument("SSC volume: world axes must be a permutation of x, y, z");
    }
    used[size_t(w)] = true;
    if (sign[size_t(n)] != 1 && sign[size_t(n)] != -1) {
      throw std::invalid_argument("SSC volume: axis signs must be +1 or -1");
    }
  }
  if (world_axis[1] != 2 || sign[1] != 1) {
    throw std::invalid_argument("SSC volume: tensor axis 1 (height) must be world +z");
  }
  if (!(fine_voxel_m > 0.0) || !origin_W.allFinite()) {
    throw std::invalid_argument("SSC volume: origin must be finite and the voxel size positive");
  }
}

SscVolume SscVolume::nyuConvention(const Vec3d& origin_W) {
  return SscVolume(origin_W, {1, 2, 0}, {1, 1, 1}, 0.02);
}

bool SscVolume::fineVoxelOf(const Vec3d& p_W, Vec3i* fine) const {
  const Vec3d q = toVolume(p_W);
  for (int n = 0; n < 3; ++n) {
    const double f = std::floor(q[n] / fine_voxel_m_);
    if (!(f >= 0.0 && f < kSscFineDims[size_t(n)])) return false;
    (*fine)[n] = int(f);
  }
  return true;
}

bool SscVolume::alignedTo(double map_voxel_m) const {
  if (std::abs(coarseVoxelM() - map_voxel_m) > 1e-12 * map_voxel_m) return false;
  for (int n = 0; n < 3; ++n) {
    const double k = origin_W_[n] / map_voxel_m;
    if (std::abs(k - std::round(k)) > 1e-6) return false;
  }
  return true;
}

Vec3i SscVolume::mapVoxelOf(const Vec3i& coarse) const {
  const double v = coarseVoxelM();
  Vec3i m;
  for (int n = 0; n < 3; ++n) {
    const int w = world_axis_[size_t(n)];
    const long o = std::lround(origin_W_[w] / v);
    m[w] = int(sign_[size_t(n)] > 0 ? o + coarse[n] : o - coarse[n] - 1);
  }
  return m;
}

void SscPlacementConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".forward_offset_m", forward_offset_m, -4.8, 4.8);
  requireInRange(prefix + ".lateral_offset_m", lateral_offset_m, -2.4, 2.4);
  requireInRange(prefix + ".floor_voxels_below", floor_voxels_below, 0, 8);
}

SscVolume placeSscVolume(const Transform& T_W_C, const SscPlacementConfig& config,
                         double map_voxel_m) {
  const Mat3d R = T_W_C.linear();
  Vec2d h(R(0, 2), R(1, 2));  // optical axis, horizontal part
  if (h.norm() < 1e-6) h = Vec2d(-R(0, 1), -R(1, 1));  // image up (camera −y)
  const double heading = std::atan2(h.y(), h.x());
  const int quadrant = int(((std::lround(heading / (M_PI / 2)) % 4) + 4) % 4);
  // a along +x, +y, −x, −y; c = a × z.
  static const std::array<std::array<int, 4>, 4> kAxes = {{
      {0, 1, 1, -1},   // a = +x, c = −y
      {1, 1, 0, 1},    // a = +y, c = +x
      {0, -1, 1, 1},   // a = −x, c = +y
      {1, -1, 0, -1},  // a = −y, c = −x
  }};
  const auto& ax = kAxes[size_t(quadrant)];
  const int wa = ax[0], sa = ax[1], wc = ax[2], sc = ax[3];
  const Vec3d t = T_W_C.translation();
  const double depth_c = kSscCoarseDims[2] * map_voxel_m;
  auto snap = [&](double x) { return std::round(x / map_voxel_m) * map_voxel_m; };
  Vec3d origin;
  origin[wa] = snap(t[wa] + sa * config.forward_offset_m);
  origin[wc] = snap(t[wc] - sc * (0.5 * depth_c - config.lateral_offset_m));
  origin[2] = -config.floor_voxels_below * map_voxel_m;
  return SscVolume(origin, {wa, 2, wc}, {sa, 1, sc}, map_voxel_m / kSscScale);
}

}  // namespace foresight
