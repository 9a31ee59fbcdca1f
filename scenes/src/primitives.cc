#include "foresight/scenes/primitives.h"

#include <cmath>

#include "foresight/common/check.h"

namespace foresight {
namespace {

// Corners of a unit box indexed by bits (x, y, z); faces listed counter-clockwise from outside.
constexpr int kBoxFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

TriangleMesh boxFromCorners(const Vec3d (&c)[8]) {
  TriangleMesh m;
  for (const auto& p : c) m.vertices.push_back(p.cast<float>());
  for (const auto& f : kBoxFaces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

}  // namespace

TriangleMesh makeBox(const Aabb& box) {
  Vec3d c[8];
  for (int i = 0; i < 8; ++i) {
    c[i] = Vec3d((i & 1) ? box.max.x() : box.min.x(), (i & 2) ? box.max.y() : box.min.y(),
                 (i & 4) ? box.max.z() : box.min.z());
  }
  return boxFromCorners(c);
}

TriangleMesh makeOrientedBox(const Vec3d& center, const Vec3d& half, double yaw_rad) {
  const Eigen::AngleAxisd R(yaw_rad, Vec3d::UnitZ());
  Vec3d c[8];
  for (int i = 0; i < 8; ++i) {
    const Vec3d local((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                      (i & 4) ? half.z() : -half.z());
    c[i] = center + R * local;
  }
  return boxFromCorners(c);
}

TriangleMesh makeCylinder(const Vec3d& base_center, double radius, double height, int segments) {
  FORESIGHT_CHECK(segments >= 3, "a cylinder needs at least 3 segments");
  TriangleMesh m;
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * M_PI * i / segments;
      m.vertices.push_back((base_center + Vec3d(radius * std::cos(a), radius * std::sin(a),
                                                k * height))
                               .cast<float>());
    }
  }
  const int bottom = int(m.vertices.size());
  m.vertices.push_back(base_center.cast<float>());
  m.vertices.push_back((base_center + Vec3d(0, 0, height)).cast<float>());
  const int top = bottom + 1;
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    m.triangles.emplace_back(i, j, segments + j);
    m.triangles.emplace_back(i, segments + j, segments + i);
    m.triangles.emplace_back(bottom, j, i);
    m.triangles.emplace_back(top, segments + i, segments + j);
  }
  return m;
}

TriangleMesh makeSphere(const Vec3d& center, double radius, int stacks, int slices) {
  FORESIGHT_CHECK(stacks >= 2 && slices >= 3, "sphere resolution too low");
  TriangleMesh m;
  m.vertices.push_back((center + Vec3d(0, 0, -radius)).cast<float>());
  for (int s = 1; s < stacks; ++s) {
    const double phi = -M_PI / 2 + M_PI * s / stacks;
    for (int i = 0; i < slices; ++i) {
      const double a = 2.0 * M_PI * i / slices;
      m.vertices.push_back((center + radius * Vec3d(std::cos(phi) * std::cos(a),
                                                    std::cos(phi) * std::sin(a), std::sin(phi)))
                               .cast<float>());
    }
  }
  const int north = int(m.vertices.size());
  m.vertices.push_back((center + Vec3d(0, 0, radius)).cast<float>());
  auto ring = [&](int s, int i) { return 1 + (s - 1) * slices + (i % slices); };
  for (int i = 0; i < slices; ++i) m.triangles.emplace_back(0, ring(1, i + 1), ring(1, i));
  for (int s = 1; s + 1 < stacks; ++s) {
    for (int i = 0; i < slices; ++i) {
      m.triangles.emplace_back(ring(s, i), ring(s, i + 1), ring(s + 1, i + 1));
      m.triangles.emplace_back(ring(s, i), ring(s + 1, i + 1), ring(s + 1, i));
    }
  }
  for (int i = 0; i < slices; ++i) {
    m.triangles.emplace_back(north, ring(stacks - 1, i), ring(stacks - 1, i + 1));
  }
  return m;
}

}  // namespace foresight
