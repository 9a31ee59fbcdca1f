#pragma once
/// A planner segment as the controller flies it: a rest-to-rest straight move with a yaw turn,
/// both on minimum-jerk profiles, timed so that speed, acceleration and yaw rate stay within the
/// vehicle limits. The planner's time cost of a segment is exactly its duration.
#include <string>

#include "foresight/common/types.h"
#include "foresight/common/trajectory_point.h"

namespace foresight {

struct VehicleLimits {
  double max_speed_m_s = 3.0;
  double max_acceleration_m_s2 = 3.0;
  double max_yaw_rate_rad_s = 2.6;
  /// What the vehicle's yaw torque can deliver with the room its thrust leaves. Rotor drag
  /// torque is weak: 4 (k_m / k_f) f / J_z for a per-rotor thrust f, so 3.6 rad/s² at hover for
  /// the default quadrotor and 2.5 at the lowest collective thrust a 3 m/s² reference asks
  /// (f = m (g − 3) / 4). A turn planned faster is not flown: the yaw lags (79° seen), the
  /// camera looks away from the view the planner scored, and the position error follows.
  double max_yaw_acceleration_rad_s2 = 2.5;
  /// Shortest segment duration (a turn of a few degrees still takes this long).
  double min_duration_s = 0.5;

  void validate(const std::string& prefix) const;
};

class TrajectorySegment {
 public:
  TrajectorySegment() = default;
  /// From (p0, yaw0) at rest to (p1, yaw1) at rest, turning the short way round.
  TrajectorySegment(const Vec3d& p0, double yaw0, const Vec3d& p1, double yaw1,
                    const VehicleLimits& limits);

  double duration() const { return duration_; }
  /// The reference at time t ∈ [0, duration] from the segment's start (clamped outside).
  TrajectoryPoint at(double t) const;
  const Vec3d& start() const { return p0_; }
  const Vec3d& end() const { return p1_; }
  /// End yaw, wrapped to (−π, π].
  double endYaw() const;
  double length() const { return (p1_ - p0_).norm(); }

  /// Peak values of the profile (minimum jerk: v = 1.875 d/T, a = 5.7735 d/T², the same for yaw).
  static constexpr double kPeakVelocity = 1.875;
  static constexpr double kPeakAcceleration = 5.773502691896258;

 private:
  Vec3d p0_ = Vec3d::Zero(), p1_ = Vec3d::Zero();
  double yaw0_ = 0, dyaw_ = 0, duration_ = 0;
};

}  // namespace foresight
