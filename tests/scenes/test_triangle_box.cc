// triangleBoxOverlap (separating axes) against an independent reference: clipping the triangle
// by the six half-spaces of the box (Sutherland–Hodgman); they overlap iff something is left.
#include <gtest/gtest.h>

#include <vector>

#include "foresight/common/random.h"
#include "foresight/scenes/triangle_box.h"

namespace foresight {
namespace {

bool clipReference(const Vec3d& c, const Vec3d& h, const Vec3d& a, const Vec3d& b, const Vec3d& d) {
  std::vector<Vec3d> poly{a, b, d};
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      // Keep points with sign * (p - c)[axis] <= h[axis].
      auto inside = [&](const Vec3d& p) { return sign * (p[axis] - c[axis]) <= h[axis]; };
      std::vector<Vec3d> out;
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vec3d& p = poly[i];
        const Vec3d& q = poly[(i + 1) % poly.size()];
        const bool pi = inside(p), qi = inside(q);
        if (pi) out.push_back(p);
        if (pi != qi) {
          const double fp = sign * (p[axis] - c[axis]) - h[axis];
          const double fq = sign * (q[axis] - c[axis]) - h[axis];
          out.push_back(p + (q - p) * (fp / (fp - fq)));
        }
      }
      poly = out;
      if (poly.empty()) return false;
    }
  }
  return true;
}

TEST(TriangleBox, AgreesWithClippingOnRandomCases) {
  Rng rng(11);
  int overlaps = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Vec3d c(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec3d h(rng.uniform(0.05, 0.5), rng.uniform(0.05, 0.5), rng.uniform(0.05, 0.5));
    auto p = [&] { return Vec3d(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)); };
    const Vec3d a = p(), b = p(), d = p();
    const bool expected = clipReference(c, h, a, b, d);
    overlaps += expected;
    ASSERT_EQ(triangleBoxOverlap(c, h, a, b, d), expected) << "case " << i;
  }
  // Both outcomes must be well represented for the comparison to mean anything.
  EXPECT_GT(overlaps, n / 10);
  EXPECT_LT(overlaps, n * 9 / 10);
}

TEST(TriangleBox, TriangleCrossingBoxWithoutVertexInside) {
  // A large triangle slicing through the box: no vertex inside, no box corner inside.
  EXPECT_TRUE(triangleBoxOverlap(Vec3d::Zero(), Vec3d::Constant(0.1), Vec3d(-5, -5, 0.05),
                                 Vec3d(5, -5, 0.05), Vec3d(0, 5, 0.05)));
  EXPECT_FALSE(triangleBoxOverlap(Vec3d::Zero(), Vec3d::Constant(0.1), Vec3d(-5, -5, 0.15),
                                  Vec3d(5, -5, 0.15), Vec3d(0, 5, 0.15)));
  // Bounding boxes overlap on every axis, yet the plane x + y = 2.1 passes beside the box's
  // vertical edge (x + y <= 2 inside); x + y = 1.9 cuts the corner.
  EXPECT_FALSE(triangleBoxOverlap(Vec3d::Zero(), Vec3d::Constant(1.0), Vec3d(2.1, 0.0, -3),
                                  Vec3d(0.0, 2.1, -3), Vec3d(1.05, 1.05, 3)));
  EXPECT_TRUE(triangleBoxOverlap(Vec3d::Zero(), Vec3d::Constant(1.0), Vec3d(1.9, 0.0, -3),
                                 Vec3d(0.0, 1.9, -3), Vec3d(0.95, 0.95, 3)));
}

}  // namespace
}  // namespace foresight
