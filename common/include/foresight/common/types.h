#pragma once
/// Eigen aliases shared by every module. Geometry (meshes, maps, images) is single precision;
/// poses and dynamics are double precision.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace foresight {

using Vec3f = Eigen::Vector3f;
using Vec3d = Eigen::Vector3d;
using Vec3i = Eigen::Vector3i;
using Vec2d = Eigen::Vector2d;
using Mat3d = Eigen::Matrix3d;
using Quatd = Eigen::Quaterniond;
/// Rigid transform; `T_A_B` maps coordinates in frame B to frame A.
using Transform = Eigen::Isometry3d;

/// Axis-aligned box [min, max] in metres.
struct Aabb {
  Vec3d min = Vec3d::Constant(std::numeric_limits<double>::infinity());
  Vec3d max = Vec3d::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return (max.array() < min.array()).any(); }
  void extend(const Vec3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Aabb& o) {
    if (o.empty()) return;
    extend(o.min);
    extend(o.max);
  }
  Vec3d size() const { return max - min; }
  Vec3d center() const { return 0.5 * (min + max); }
  bool contains(const Vec3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  /// True if the interiors overlap by more than `eps` along every axis.
  bool overlaps(const Aabb& o, double eps = 0.0) const {
    return (min.array() + eps < o.max.array()).all() && (o.min.array() + eps < max.array()).all();
  }
};

}  // namespace foresight
