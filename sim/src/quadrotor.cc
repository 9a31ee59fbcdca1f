#include "foresight/sim/quadrotor.h"

#include <algorithm>
#include <cmath>

#include "foresight/common/check.h"

namespace foresight {

void QuadrotorConfig::validate(const std::string& prefix) const {
  requireAbove(prefix + ".mass_kg", mass_kg, 0.0);
  for (int i = 0; i < 3; ++i) {
    requireAbove(prefix + ".inertia_kgm2[" + std::to_string(i) + "]", inertia_kgm2[i], 0.0);
  }
  requireAbove(prefix + ".arm_length_m", arm_length_m, 0.0);
  requireAbove(prefix + ".thrust_coefficient", thrust_coefficient, 0.0);
  requireInRange(prefix + ".torque_coefficient", torque_coefficient, 0.0, 1.0);
  requireAbove(prefix + ".max_rotor_speed_rad_s", max_rotor_speed_rad_s, 0.0);
  requireInRange(prefix + ".min_rotor_speed_rad_s", min_rotor_speed_rad_s, 0.0,
                 max_rotor_speed_rad_s);
  requireAbove(prefix + ".motor_time_constant_up_s", motor_time_constant_up_s, 0.0);
  requireAbove(prefix + ".motor_time_constant_down_s", motor_time_constant_down_s, 0.0);
  requireInRange(prefix + ".rotor_drag_coefficient", rotor_drag_coefficient, 0.0, 1.0);
  requireInRange(prefix + ".collision_radius_m", collision_radius_m, 0.01, 2.0);
  if (!(thrustToWeight() >= 1.0)) {
    throwInvalid(prefix + ".max_rotor_speed_rad_s",
                 "gives a thrust-to-weight ratio of " + std::to_string(thrustToWeight()) +
                     ", must be >= 1 to fly");
  }
}

RotorLayout::RotorLayout(double arm_length_m) {
  for (int i = 0; i < 4; ++i) {
    const double a = M_PI / 4 + i * M_PI / 2;
    position_B[size_t(i)] = Vec3d(arm_length_m * std::cos(a), arm_length_m * std::sin(a), 0.0);
    yaw_sign[size_t(i)] = (i % 2 == 0) ? 1.0 : -1.0;
  }
}

namespace {

// Largest s in [0, 1] with lo <= base + s * delta <= hi elementwise (base already inside).
double fitScale(const Eigen::Vector4d& base, const Eigen::Vector4d& delta, double lo, double hi) {
  double s = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (delta[i] > 0) s = std::min(s, (hi - base[i]) / delta[i]);
    if (delta[i] < 0) s = std::min(s, (lo - base[i]) / delta[i]);
  }
  return std::clamp(s, 0.0, 1.0);
}

}  // namespace

RotorMixer::RotorMixer(const QuadrotorConfig& q)
    : f_min_(q.thrust_coefficient * q.min_rotor_speed_rad_s * q.min_rotor_speed_rad_s),
      f_max_(q.thrust_coefficient * q.max_rotor_speed_rad_s * q.max_rotor_speed_rad_s) {
  const RotorLayout layout(q.arm_length_m);
  const double km_over_kf = q.torque_coefficient / q.thrust_coefficient;
  for (int i = 0; i < 4; ++i) {
    const Vec3d& p = layout.position_B[size_t(i)];
    A_(0, i) = 1.0;
    A_(1, i) = p.y();  // thrust along +z at (x, y): torque = p x f = (y f, -x f, 0)
    A_(2, i) = -p.x();
    A_(3, i) = layout.yaw_sign[size_t(i)] * km_over_kf;
  }
  A_inv_ = A_.inverse();
}

Eigen::Vector4d RotorMixer::allocate(double thrust_N, const Vec3d& torque_B) const {
  const double thrust = std::isfinite(thrust_N) ? std::clamp(thrust_N, 4 * f_min_, 4 * f_max_)
                                                : 4 * f_min_;
  const Vec3d tau = torque_B.allFinite() ? torque_B : Vec3d::Zero();
  // 1. Roll/pitch torque keeps the vehicle upright: scaled down only if its spread alone does
  //    not fit between the rotor limits.
  Eigen::Vector4d roll_pitch = A_inv_ * Eigen::Vector4d(0, tau.x(), tau.y(), 0);
  const double spread = roll_pitch.maxCoeff() - roll_pitch.minCoeff();
  if (spread > f_max_ - f_min_) roll_pitch *= (f_max_ - f_min_) / spread;
  // 2. Collective thrust: as commanded where the roll/pitch mix leaves room, else the nearest.
  const double per_rotor = std::clamp(0.25 * thrust, f_min_ - roll_pitch.minCoeff(),
                                      f_max_ - roll_pitch.maxCoeff());
  const Eigen::Vector4d f = Eigen::Vector4d::Constant(per_rotor) + roll_pitch;
  // 3. Yaw torque gets the headroom that is left (thrust priority over yaw).
  const Eigen::Vector4d yaw = A_inv_ * Eigen::Vector4d(0, 0, 0, tau.z());
  return (f + fitScale(f, yaw, f_min_, f_max_) * yaw).cwiseMax(f_min_).cwiseMin(f_max_);
}

Eigen::Vector4d stepMotors(const QuadrotorConfig& q, const Eigen::Vector4d& w,
                           const Eigen::Vector4d& w_cmd, double dt_s) {
  Eigen::Vector4d out;
  for (int i = 0; i < 4; ++i) {
    const double target = std::clamp(w_cmd[i], q.min_rotor_speed_rad_s, q.max_rotor_speed_rad_s);
    const double tau = target > w[i] ? q.motor_time_constant_up_s : q.motor_time_constant_down_s;
    out[i] = target + (w[i] - target) * std::exp(-dt_s / tau);
  }
  return out;
}

}  // namespace foresight
