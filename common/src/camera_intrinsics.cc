#include "foresight/common/camera_intrinsics.h"

#include <cmath>

#include "foresight/common/check.h"

namespace foresight {

CameraIntrinsics CameraIntrinsics::fromHorizontalFov(int width, int height, double hfov_rad) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.fy = k.fx;
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  return k;
}

void CameraIntrinsics::validate(const std::string& prefix) const {
  requireInRange(prefix + ".width", width, 8, 8192);
  requireInRange(prefix + ".height", height, 8, 8192);
  requireAbove(prefix + ".fx", fx, 0.0);
  requireAbove(prefix + ".fy", fy, 0.0);
  requireInRange(prefix + ".cx", cx, 0.0, width);
  requireInRange(prefix + ".cy", cy, 0.0, height);
}

}  // namespace foresight
