#include "foresight/planning/trajectory_segment.h"

#include <algorithm>
#include <cmath>

#include "foresight/common/check.h"

namespace foresight {

void VehicleLimits::validate(const std::string& prefix) const {
  requireInRange(prefix + ".max_speed_m_s", max_speed_m_s, 0.05, 20.0);
  requireInRange(prefix + ".max_acceleration_m_s2", max_acceleration_m_s2, 0.05, 20.0);
  requireInRange(prefix + ".max_yaw_rate_rad_s", max_yaw_rate_rad_s, 0.05, 10.0);
  requireInRange(prefix + ".max_yaw_acceleration_rad_s2", max_yaw_acceleration_rad_s2, 0.05, 50.0);
  requireInRange(prefix + ".min_duration_s", min_duration_s, 0.0, 10.0);
}

TrajectorySegment::TrajectorySegment(const Vec3d& p0, double yaw0, const Vec3d& p1, double yaw1,
                                     const VehicleLimits& limits)
    : p0_(p0), p1_(p1), yaw0_(yaw0), dyaw_(std::remainder(yaw1 - yaw0, 2 * M_PI)) {
  const double d = (p1 - p0).norm();
  duration_ = std::max({limits.min_duration_s, kPeakVelocity * d / limits.max_speed_m_s,
                        std::sqrt(kPeakAcceleration * d / limits.max_acceleration_m_s2),
                        kPeakVelocity * std::abs(dyaw_) / limits.max_yaw_rate_rad_s,
                        std::sqrt(kPeakAcceleration * std::abs(dyaw_) /
                                  limits.max_yaw_acceleration_rad_s2)});
  FORESIGHT_CHECK(duration_ > 0, "a segment needs a positive duration");
}

TrajectoryPoint TrajectorySegment::at(double t) const {
  const double T = duration_;
  const double tau = std::clamp(t / T, 0.0, 1.0);
  const double t2 = tau * tau, t3 = t2 * tau;
  const double s = 10 * t3 - 15 * t3 * tau + 6 * t3 * t2;
  const bool moving = t > 0 && t < T;
  const double ds = moving ? (30 * t2 - 60 * t3 + 30 * t2 * t2) / T : 0.0;
  const double dds = moving ? (60 * tau - 180 * t2 + 120 * t3) / (T * T) : 0.0;
  const double ddds = moving ? (60 - 360 * tau + 360 * t2) / (T * T * T) : 0.0;
  const Vec3d d = p1_ - p0_;
  TrajectoryPoint p;
  p.position_W = p0_ + d * s;
  p.velocity_W = d * ds;
  p.acceleration_W = d * dds;
  p.jerk_W = d * ddds;
  p.yaw_rad = yaw0_ + dyaw_ * s;
  p.yaw_rate_rad_s = dyaw_ * ds;
  p.yaw_acceleration_rad_s2 = dyaw_ * dds;
  return p;
}

double TrajectorySegment::endYaw() const { return std::remainder(yaw0_ + dyaw_, 2 * M_PI); }

}  // namespace foresight
