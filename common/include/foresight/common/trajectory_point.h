#pragma once
/// A sample of a time-parametrised reference trajectory (world frame): what the planner's
/// segments produce and the SE(3) controller tracks. In common so that planning need not link sim.
#include "foresight/common/types.h"

namespace foresight {

struct TrajectoryPoint {
  Vec3d position_W = Vec3d::Zero();
  Vec3d velocity_W = Vec3d::Zero();
  Vec3d acceleration_W = Vec3d::Zero();
  Vec3d jerk_W = Vec3d::Zero();
  double yaw_rad = 0.0;
  double yaw_rate_rad_s = 0.0;
  double yaw_acceleration_rad_s2 = 0.0;
};

}  // namespace foresight
