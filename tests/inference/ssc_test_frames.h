#pragma once
// Camera poses and the analytic wall frame shared by the SSC encoder tests.
#include "foresight/common/camera_intrinsics.h"
#include "foresight/common/image.h"
#include "foresight/inference/ssc_volume.h"

namespace foresight::test {

inline constexpr double kV = 0.08;

// Optical camera frame looking along world `heading` (radians) with pitch `pitch` (down > 0).
inline Transform cameraPose(const Vec3d& p, double heading, double pitch = 0.0, double roll = 0.0) {
  // Body: x forward, y left, z up; optical: z forward, x right, y down.
  Mat3d R_W_B = (Eigen::AngleAxisd(heading, Vec3d::UnitZ()) *
                 Eigen::AngleAxisd(pitch, Vec3d::UnitY()) * Eigen::AngleAxisd(roll, Vec3d::UnitX()))
                    .toRotationMatrix();
  Mat3d R_B_C;
  R_B_C << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Transform T = Transform::Identity();
  T.linear() = R_W_B * R_B_C;
  T.translation() = p;
  return T;
}

/// A 640×480, 90° camera at (0.01, 0, 1.2) looking along +x at a wall 3 m ahead (x = 3.01).
struct WallFrame {
  CameraIntrinsics K = CameraIntrinsics::fromHorizontalFov(640, 480, M_PI / 2);
  Transform T = cameraPose(Vec3d(0.01, 0.0, 1.2), 0.0);
  DepthImage depth{640, 480, 3.0f};
  SscVolume volume = placeSscVolume(T, SscPlacementConfig{}, kV);
};

}  // namespace foresight::test
