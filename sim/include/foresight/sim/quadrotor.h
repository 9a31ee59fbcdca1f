#pragma once
/// X-quadrotor model (DESIGN.md §4): four rotors with thrust k_f w^2, reaction torque k_m w^2,
/// first-order motor lag and linear rotor drag. Defaults follow RotorS' Firefly-class vehicle
/// scaled to 1.5 kg and a thrust-to-weight ratio of 2.3.
#include <array>
#include <string>

#include "foresight/common/types.h"

namespace foresight {

inline constexpr double kGravityMps2 = 9.81;

struct QuadrotorConfig {
  double mass_kg = 1.5;
  /// Principal moments of inertia about body x, y, z.
  Vec3d inertia_kgm2 = Vec3d(0.035, 0.035, 0.065);
  /// Distance from the centre to each rotor; rotors at ±45° and ±135° (X frame).
  double arm_length_m = 0.215;
  /// Thrust per rotor = thrust_coefficient * w^2 (N per (rad/s)^2).
  double thrust_coefficient = 8.54858e-06;
  /// Reaction torque per rotor = torque_coefficient * w^2 (N m per (rad/s)^2).
  double torque_coefficient = 1.3678e-07;
  double max_rotor_speed_rad_s = 995.0;
  double min_rotor_speed_rad_s = 0.0;
  /// First-order motor lag towards a higher / a lower commanded speed.
  double motor_time_constant_up_s = 0.0125;
  double motor_time_constant_down_s = 0.025;
  /// Linear rotor drag: F = -rotor_drag_coefficient * sum(w) * v_perp (body x, y).
  double rotor_drag_coefficient = 8.06428e-05;
  /// Collision sphere of the body (the thesis's collision radius).
  double collision_radius_m = 0.1;

  double maxThrustN() const { return 4.0 * thrust_coefficient * max_rotor_speed_rad_s * max_rotor_speed_rad_s; }
  double thrustToWeight() const { return maxThrustN() / (mass_kg * kGravityMps2); }
  /// Throws std::invalid_argument naming `prefix.<field>`: mass <= 0, non-positive inertia or
  /// time constants, thrust-to-weight < 1, ...
  void validate(const std::string& prefix) const;
};

/// Rotor positions in the body frame and yaw-torque signs: rotor i at angle 45° + 90° i,
/// spinning so that rotors 0 and 2 produce +z reaction torque, 1 and 3 -z.
struct RotorLayout {
  std::array<Vec3d, 4> position_B;
  std::array<double, 4> yaw_sign;
  explicit RotorLayout(double arm_length_m);
};

/// Maps between rotor thrusts and the body wrench. The allocation matrix and its inverse are
/// built once per vehicle, not once per control step.
class RotorMixer {
 public:
  explicit RotorMixer(const QuadrotorConfig& q);

  /// Wrench (collective thrust along body z, body torques) of rotor thrusts `f` (N).
  Eigen::Vector4d wrench(const Eigen::Vector4d& f) const { return A_ * f; }

  /// Rotor thrusts for a commanded collective thrust and body torque, each in [f_min, f_max].
  /// Saturation order: roll/pitch torque first (scaled down only if it cannot fit at all,
  /// since losing it loses the attitude), then the collective thrust (moved as little as the
  /// roll/pitch mix needs), then yaw with what is left (thrust priority over yaw). Non-finite
  /// commands give minimum thrust and no torque.
  Eigen::Vector4d allocate(double thrust_N, const Vec3d& torque_B) const;

 private:
  Eigen::Matrix4d A_;      ///< rows: collective thrust, torque x, y, z; columns: rotors
  Eigen::Matrix4d A_inv_;
  double f_min_, f_max_;   ///< per-rotor thrust limits (N)
};

/// First-order motor response over dt, exact for a constant command.
Eigen::Vector4d stepMotors(const QuadrotorConfig& q, const Eigen::Vector4d& w,
                           const Eigen::Vector4d& w_cmd, double dt_s);

}  // namespace foresight
