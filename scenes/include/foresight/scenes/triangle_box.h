#pragma once
/// Exact triangle / axis-aligned box overlap (separating axis theorem, Akenine-Möller 2001):
/// the 3 box axes, the triangle normal and the 9 edge cross products.
#include "foresight/common/types.h"

namespace foresight {

/// True if the closed triangle (v0, v1, v2) and the closed box center ± half intersect.
bool triangleBoxOverlap(const Vec3d& center, const Vec3d& half, const Vec3d& v0, const Vec3d& v1,
                        const Vec3d& v2);

}  // namespace foresight
