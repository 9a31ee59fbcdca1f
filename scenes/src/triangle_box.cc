#include "foresight/scenes/triangle_box.h"

#include <algorithm>

namespace foresight {
namespace {

// Projects the triangle and the box on `axis`; true if the projections are disjoint.
bool separated(const Vec3d& axis, const Vec3d& a, const Vec3d& b, const Vec3d& c,
               const Vec3d& half) {
  const double pa = axis.dot(a), pb = axis.dot(b), pc = axis.dot(c);
  const double r = half.x() * std::abs(axis.x()) + half.y() * std::abs(axis.y()) +
                   half.z() * std::abs(axis.z());
  return std::min({pa, pb, pc}) > r || std::max({pa, pb, pc}) < -r;
}

}  // namespace

bool triangleBoxOverlap(const Vec3d& center, const Vec3d& half, const Vec3d& v0, const Vec3d& v1,
                        const Vec3d& v2) {
  const Vec3d a = v0 - center, b = v1 - center, c = v2 - center;
  // Box face normals: the triangle's bounding box against the box.
  for (int k = 0; k < 3; ++k) {
    if (std::min({a[k], b[k], c[k]}) > half[k] || std::max({a[k], b[k], c[k]}) < -half[k]) {
      return false;
    }
  }
  const Vec3d e[3] = {b - a, c - b, a - c};
  // Triangle normal: plane against box.
  const Vec3d n = e[0].cross(e[1]);
  if (n.squaredNorm() > 0.0 && separated(n, a, b, c, half)) return false;
  // Edge x box-axis cross products.
  for (const auto& edge : e) {
    for (int k = 0; k < 3; ++k) {
      const Vec3d axis = edge.cross(Vec3d::Unit(k));
      if (axis.squaredNorm() > 0.0 && separated(axis, a, b, c, half)) return false;
    }
  }
  return true;
}

}  // namespace foresight
