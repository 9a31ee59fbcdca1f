#include "foresight/sim/se3_controller.h"

#include <algorithm>
#include <cmath>

#include "foresight/common/check.h"

namespace foresight {

void Se3ControllerConfig::validate(const std::string& prefix) const {
  for (int i = 0; i < 3; ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    requireAbove(prefix + ".position_gain" + k, position_gain[i], 0.0);
    requireAbove(prefix + ".velocity_gain" + k, velocity_gain[i], 0.0);
    requireAbove(prefix + ".attitude_gain" + k, attitude_gain[i], 0.0);
    requireAbove(prefix + ".angular_rate_gain" + k, angular_rate_gain[i], 0.0);
  }
  requireInRange(prefix + ".max_position_error_m", max_position_error_m, 0.05, 100.0);
  requireInRange(prefix + ".max_tilt_deg", max_tilt_deg, 5.0, 80.0);
  requireInRange(prefix + ".min_vertical_accel_g", min_vertical_accel_g, 0.01, 1.0);
  requireInRange(prefix + ".max_desired_rate_rad_s", max_desired_rate_rad_s, 0.1, 50.0);
}

Se3Controller::Se3Controller(const QuadrotorConfig& vehicle, const Se3ControllerConfig& config)
    : vehicle_(vehicle), config_(config), mixer_(vehicle) {
  vehicle_.validate("vehicle");
  config_.validate("controller");
}

namespace {

Vec3d vee(const Mat3d& S) { return Vec3d(S(2, 1), S(0, 2), S(1, 0)); }

Mat3d hat(const Vec3d& w) {
  Mat3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

bool finite(const TrajectoryPoint& r) {
  return r.position_W.allFinite() && r.velocity_W.allFinite() && r.acceleration_W.allFinite() &&
         r.jerk_W.allFinite() && std::isfinite(r.yaw_rad) && std::isfinite(r.yaw_rate_rad_s) &&
         std::isfinite(r.yaw_acceleration_rad_s2);
}

}  // namespace

ControlOutput Se3Controller::compute(const VehicleState& s, const TrajectoryPoint& ref_in,
                                     const Eigen::Vector4d& rotor_speeds) const {
  const double m = vehicle_.mass_kg;
  const Vec3d J = vehicle_.inertia_kgm2;
  const Vec3d e3 = Vec3d::UnitZ();
  // A broken reference holds the current position level instead of propagating NaN.
  TrajectoryPoint ref = ref_in;
  if (!finite(ref)) {
    ref = TrajectoryPoint{};
    ref.position_W = s.position_W;
  }
  const Mat3d& R = s.R_W_B;
  const Vec3d& W = s.angular_velocity_B;

  // Translational law: desired acceleration, with the tilt and vertical limits.
  Vec3d e_x = s.position_W - ref.position_W;
  if (e_x.norm() > config_.max_position_error_m) e_x *= config_.max_position_error_m / e_x.norm();
  const Vec3d e_v = s.velocity_W - ref.velocity_W;
  Vec3d a = -config_.position_gain.cwiseProduct(e_x) - config_.velocity_gain.cwiseProduct(e_v) +
            kGravityMps2 * e3 + ref.acceleration_W;
  if (config_.drag_feedforward) {
    // The model's drag force is -k_d sum(w) v_perp; the controller adds what it will take away.
    const Mat3d P = R * Eigen::Vector3d(1, 1, 0).asDiagonal() * R.transpose();
    a += vehicle_.rotor_drag_coefficient * rotor_speeds.sum() * (P * s.velocity_W) / m;
  }
  bool limited = a.z() < config_.min_vertical_accel_g * kGravityMps2;
  a.z() = std::max(a.z(), config_.min_vertical_accel_g * kGravityMps2);
  const double max_h = a.z() * std::tan(config_.max_tilt_deg * M_PI / 180.0);
  const double h = std::hypot(a.x(), a.y());
  if (h > max_h) {
    a.x() *= max_h / h;
    a.y() *= max_h / h;
    limited = true;
  }
  const Vec3d F_des = m * a;

  // Desired attitude: thrust axis along F_des, heading from the reference yaw.
  const Vec3d b3 = F_des.normalized();
  const Vec3d b1c(std::cos(ref.yaw_rad), std::sin(ref.yaw_rad), 0.0);
  Vec3d b2 = b3.cross(b1c);
  if (b2.norm() < 1e-6) b2 = b3.cross(Vec3d::UnitX());  // heading undefined at 90° tilt
  b2.normalize();
  const Vec3d b1 = b2.cross(b3);
  Mat3d R_d;
  R_d << b1, b2, b3;

  ControlOutput out;
  out.R_W_desired = R_d;
  out.thrust_N = F_des.dot(R * e3);

  // Desired angular velocity from the jerk (differential flatness), in the desired frame. A
  // limited command means the reference is not being flown, so its jerk says nothing about the
  // attitude's motion: only the yaw rate is kept then.
  const double f_mag = std::max(F_des.norm(), 1e-6);
  const Vec3d h_w = limited ? Vec3d::Zero()
                            : Vec3d((m / f_mag) * (ref.jerk_W - b3.dot(ref.jerk_W) * b3));
  const Vec3d W_d = Vec3d(-h_w.dot(b2), h_w.dot(b1), ref.yaw_rate_rad_s * e3.dot(b3))
                        .cwiseMax(-config_.max_desired_rate_rad_s)
                        .cwiseMin(config_.max_desired_rate_rad_s);

  // Desired angular acceleration: the reference's yaw acceleration about the thrust axis (its
  // roll/pitch part, from the snap, is left out). Without it the yaw loop lags a turn by the
  // error its gain needs to make the torque (~α/k_R: 20° at 5.6 rad/s², a min-jerk turn of π in
  // 1.9 s), and the camera points away from the view the planner scored.
  const Vec3d dW_d(0, 0, limited ? 0.0 : ref.yaw_acceleration_rad_s2 * e3.dot(b3));

  // Rotational law (Lee et al. 2010, eq. 12-13).
  const Vec3d e_R = 0.5 * vee(R_d.transpose() * R - R.transpose() * R_d);
  const Vec3d W_d_B = R.transpose() * R_d * W_d;
  const Vec3d e_W = W - W_d_B;
  const Vec3d JW = J.cwiseProduct(W);
  out.torque_B = J.cwiseProduct(-config_.attitude_gain.cwiseProduct(e_R) -
                                config_.angular_rate_gain.cwiseProduct(e_W)) +
                 W.cross(JW) - J.cwiseProduct(hat(W) * W_d_B - R.transpose() * R_d * dW_d);

  const Eigen::Vector4d f = mixer_.allocate(out.thrust_N, out.torque_B);
  for (int i = 0; i < 4; ++i) {
    out.rotor_speed_cmd[i] = std::sqrt(std::max(0.0, f[i]) / vehicle_.thrust_coefficient);
  }
  return out;
}

}  // namespace foresight
