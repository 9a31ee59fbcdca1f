#include "foresight/pipeline/camera_paths.h"

#include <cmath>

namespace foresight {

std::vector<Transform> roomLoopPoses(const Scene& scene, const Transform& T_B_C, int n) {
  Aabb room = scene.bounds;
  if (!scene.rooms.empty()) room = scene.rooms.front().interior;
  const Vec3d c = room.center();
  const double rx = 0.3 * room.size().x(), ry = 0.3 * room.size().y();
  std::vector<Transform> out;
  for (int k = 0; k < n; ++k) {
    const double s = 2 * M_PI * k / n;
    Transform T_W_B = Transform::Identity();
    T_W_B.translation() = Vec3d(c.x() + rx * std::cos(s), c.y() + ry * std::sin(s), 1.5);
    T_W_B.linear() = (Eigen::AngleAxisd(s + 0.8 * std::sin(3 * s), Vec3d::UnitZ()) *
                      Eigen::AngleAxisd(0.15 * std::sin(5 * s), Vec3d::UnitY()))
                         .toRotationMatrix();
    out.push_back(T_W_B * T_B_C);
  }
  return out;
}

}  // namespace foresight
