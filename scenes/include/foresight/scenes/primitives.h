#pragma once
/// Closed primitive meshes, outward-facing counter-clockwise triangles.
#include "foresight/scenes/scene.h"

namespace foresight {

/// Axis-aligned box.
TriangleMesh makeBox(const Aabb& box);
/// Box of half extents `half` rotated by `yaw_rad` about z around `center`.
TriangleMesh makeOrientedBox(const Vec3d& center, const Vec3d& half, double yaw_rad);
/// Vertical cylinder standing on `base_center`, `segments` sides (>= 3), capped.
TriangleMesh makeCylinder(const Vec3d& base_center, double radius, double height, int segments);
/// UV sphere, closed.
TriangleMesh makeSphere(const Vec3d& center, double radius, int stacks, int slices);

}  // namespace foresight
