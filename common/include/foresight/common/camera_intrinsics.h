#pragma once
/// Pinhole intrinsics of an optical camera frame C (z forward, x right, y down).
#include "foresight/common/types.h"

namespace foresight {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 320.0;
  double fy = 320.0;
  double cx = 320.0;
  double cy = 240.0;

  /// Square pixels, principal point at the image centre, horizontal field of view in radians.
  static CameraIntrinsics fromHorizontalFov(int width, int height, double hfov_rad);

  /// Direction through pixel centre (u + 0.5, v + 0.5) with z = 1, in frame C. A ray point at
  /// parameter t along it has planar depth t.
  Vec3d pixelRay(double u, double v) const {
    return Vec3d((u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1.0);
  }

  /// Throws std::invalid_argument naming `prefix.<field>` when a value is out of range.
  void validate(const std::string& prefix) const;
};

}  // namespace foresight
