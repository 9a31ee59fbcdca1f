#pragma once
/// Geometric tracking controller on SE(3) (Lee, Leok, McClamroch 2010), in the z-up world of
/// DESIGN.md §3, with the desired angular velocity from the reference jerk (Mellinger & Kumar
/// 2011) and a feed-forward of the rotor drag the vehicle model predicts.
#include <string>

#include "foresight/common/trajectory_point.h"
#include "foresight/sim/quadrotor.h"

namespace foresight {

struct VehicleState {
  Vec3d position_W = Vec3d::Zero();
  Vec3d velocity_W = Vec3d::Zero();
  Mat3d R_W_B = Mat3d::Identity();
  Vec3d angular_velocity_B = Vec3d::Zero();
};

struct Se3ControllerConfig {
  /// Position and velocity gains per unit mass (1/s^2, 1/s): about 2.4 rad/s, damping ~1.
  Vec3d position_gain = Vec3d(6.0, 6.0, 6.0);
  Vec3d velocity_gain = Vec3d(4.7, 4.7, 4.7);
  /// Attitude and rate gains per unit inertia (1/s^2, 1/s): roll/pitch 12 rad/s, yaw 4 rad/s.
  Vec3d attitude_gain = Vec3d(144.0, 144.0, 16.0);
  Vec3d angular_rate_gain = Vec3d(19.2, 19.2, 6.4);
  /// The position error the law acts on is limited to this length: far from the reference the
  /// vehicle approaches at about k_x/k_v times it (1.3 m/s), instead of a saturated, overshooting
  /// sprint.
  double max_position_error_m = 1.0;
  /// The commanded acceleration is limited to this tilt from vertical ...
  double max_tilt_deg = 50.0;
  /// ... and to at least this fraction of g upwards, so the thrust direction stays defined.
  double min_vertical_accel_g = 0.3;
  /// Limit of the desired body rates taken from the reference jerk and yaw rate (rad/s): an
  /// infeasible reference must not spin the vehicle.
  double max_desired_rate_rad_s = 4.0;
  bool drag_feedforward = true;

  void validate(const std::string& prefix) const;
};

struct ControlOutput {
  double thrust_N = 0.0;
  Vec3d torque_B = Vec3d::Zero();
  Eigen::Vector4d rotor_speed_cmd = Eigen::Vector4d::Zero();
  Mat3d R_W_desired = Mat3d::Identity();
};

class Se3Controller {
 public:
  Se3Controller(const QuadrotorConfig& vehicle, const Se3ControllerConfig& config);

  /// Rotor speed commands for `state` to track `ref`. `rotor_speeds` (current, rad/s) feed the
  /// drag feed-forward. Never returns NaN: non-finite inputs give a level, gravity-only command.
  ControlOutput compute(const VehicleState& state, const TrajectoryPoint& ref,
                        const Eigen::Vector4d& rotor_speeds) const;

 private:
  QuadrotorConfig vehicle_;
  Se3ControllerConfig config_;
  RotorMixer mixer_;
};

}  // namespace foresight
