// The quadrotor in Bullet under the SE(3) controller: analytic free fall, hover, steps, lines,
// circles, yaw, saturation, collisions and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scenes.h"
#include "foresight/sim/simulator.h"

namespace foresight {
namespace {

Transform poseAt(const Vec3d& p, double yaw = 0.0) {
  Transform T = Transform::Identity();
  T.translation() = p;
  T.linear() = Eigen::AngleAxisd(yaw, Vec3d::UnitZ()).toRotationMatrix();
  return T;
}

TrajectoryPoint hold(const Vec3d& p, double yaw = 0.0) {
  TrajectoryPoint r;
  r.position_W = p;
  r.yaw_rad = yaw;
  return r;
}

double yawOf(const Mat3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

const Scene kEmpty{};

TEST(Allocation, RoundTripsFeasibleWrenchesAndKeepsThrustOverYaw) {
  const QuadrotorConfig q;
  const RotorMixer mixer(q);
  const Eigen::Vector4d f = mixer.allocate(15.0, Vec3d(0.2, -0.1, 0.05));
  const Eigen::Vector4d w = mixer.wrench(f);
  EXPECT_NEAR(w[0], 15.0, 1e-9);
  EXPECT_NEAR(w[1], 0.2, 1e-9);
  EXPECT_NEAR(w[2], -0.1, 1e-9);
  EXPECT_NEAR(w[3], 0.05, 1e-9);
  // An impossible yaw torque at hover thrust: the collective thrust is kept, yaw gets less.
  const Eigen::Vector4d g = mixer.allocate(14.7, Vec3d(0, 0, 50.0));
  const Eigen::Vector4d wg = mixer.wrench(g);
  EXPECT_NEAR(wg[0], 14.7, 1e-9);
  EXPECT_GT(wg[3], 0.0);
  EXPECT_LT(wg[3], 50.0);
  const double f_max = q.thrust_coefficient * q.max_rotor_speed_rad_s * q.max_rotor_speed_rad_s;
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(g[i], 0.0);
    EXPECT_LE(g[i], f_max + 1e-12);
  }
  const Eigen::Vector4d nan = mixer.allocate(std::nan(""), Vec3d(std::nan(""), 0, 0));
  EXPECT_TRUE(nan.allFinite());
}

TEST(Quadrotor, FreeFallMatchesAnalyticParabola) {
  SimulatorConfig c;
  c.vehicle.motor_time_constant_down_s = 1e-6;  // rotors stop at once
  Simulator sim(kEmpty, c, poseAt(Vec3d(0, 0, 10)));
  sim.setOpenLoopRotorSpeeds(Eigen::Vector4d::Zero());
  sim.advanceTo(1.0);
  ASSERT_NEAR(sim.time(), 1.0, 1e-9);
  EXPECT_NEAR(sim.state().position_W.z(), 10.0 - 0.5 * kGravityMps2, 1e-3);
  EXPECT_NEAR(sim.state().velocity_W.z(), -kGravityMps2, 1e-3);
  EXPECT_NEAR(sim.state().position_W.x(), 0.0, 1e-9);
}

TEST(Quadrotor, HoverHoldsWithinOneCentimetre) {
  Simulator sim(kEmpty, SimulatorConfig{}, poseAt(Vec3d(0, 0, 1)));
  sim.setReference([](double) { return hold(Vec3d(0, 0, 1)); });
  sim.advanceTo(2.0);
  double worst = 0;
  while (sim.time() < 10.0) {
    sim.step();
    worst = std::max(worst, (sim.state().position_W - Vec3d(0, 0, 1)).norm());
  }
  EXPECT_LT(worst, 0.01);
}

TEST(Quadrotor, OneMetreStepSettlesFastWithSmallOvershoot) {
  Simulator sim(kEmpty, SimulatorConfig{}, poseAt(Vec3d(0, 0, 1)));
  sim.setReference([](double) { return hold(Vec3d(1, 0, 1)); });
  double peak = 0, last_outside = 0;
  while (sim.time() < 8.0) {
    sim.step();
    const double x = sim.state().position_W.x();
    peak = std::max(peak, x);
    if (std::abs(x - 1.0) > 0.05) last_outside = sim.time();
  }
  EXPECT_LT(peak - 1.0, 0.2) << "overshoot";
  EXPECT_LT(last_outside, 3.0) << "settling time (5 % band)";
  EXPECT_NEAR(sim.state().position_W.x(), 1.0, 0.01);
}

double rmsTracking(Simulator& sim, const ReferenceFunction& ref, double duration) {
  sim.setReference(ref);
  double sum = 0;
  int n = 0;
  while (sim.time() < duration) {
    sim.step();
    sum += (sim.state().position_W - ref(sim.time()).position_W).squaredNorm();
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST(Quadrotor, TracksAThreeMetrePerSecondLine) {
  // 3 m/s^2 for 1 s, then 3 m/s for 3 s.
  const ReferenceFunction line = [](double t) {
    TrajectoryPoint r;
    const double a = 3.0, t1 = 1.0;
    if (t < t1) {
      r.position_W = Vec3d(0.5 * a * t * t, 0, 1);
      r.velocity_W = Vec3d(a * t, 0, 0);
      r.acceleration_W = Vec3d(a, 0, 0);
    } else {
      r.position_W = Vec3d(0.5 * a * t1 * t1 + a * t1 * (t - t1), 0, 1);
      r.velocity_W = Vec3d(a * t1, 0, 0);
    }
    return r;
  };
  Simulator sim(kEmpty, SimulatorConfig{}, poseAt(Vec3d(0, 0, 1)));
  EXPECT_LT(rmsTracking(sim, line, 4.0), 0.1);
  EXPECT_NEAR(sim.state().velocity_W.x(), 3.0, 0.1);
}

TEST(Quadrotor, TracksACircleOfOneAndAHalfMetres) {
  const double r = 1.5, omega = 1.0, ramp = 2.0;  // 1.5 m/s after the ramp
  const ReferenceFunction circle = [=](double t) {
    const double wdot = t < ramp ? omega / ramp : 0.0;
    const double w = t < ramp ? omega * t / ramp : omega;
    const double th = t < ramp ? 0.5 * omega * t * t / ramp : 0.5 * omega * ramp + omega * (t - ramp);
    const Vec3d n(std::cos(th), std::sin(th), 0), tg(-std::sin(th), std::cos(th), 0);
    TrajectoryPoint p;
    p.position_W = Vec3d(0, 0, 1) + r * n;
    p.velocity_W = r * w * tg;
    p.acceleration_W = r * wdot * tg - r * w * w * n;
    p.jerk_W = -r * w * w * w * tg - 3 * r * w * wdot * n;
    return p;
  };
  Simulator sim(kEmpty, SimulatorConfig{}, poseAt(Vec3d(r, 0, 1)));
  EXPECT_LT(rmsTracking(sim, circle, ramp + 2 * 2 * M_PI / omega), 0.1);
}

TEST(Quadrotor, TracksYawSteps) {
  Simulator sim(kEmpty, SimulatorConfig{}, poseAt(Vec3d(0, 0, 1)));
  for (double yaw : {1.0, -0.5, 2.5}) {
    sim.setReference([=](double) { return hold(Vec3d(0, 0, 1), yaw); });
    const double t_end = sim.time() + 3.0;
    double drift = 0;
    while (sim.time() < t_end) {
      sim.step();
      drift = std::max(drift, (sim.state().position_W - Vec3d(0, 0, 1)).norm());
    }
    EXPECT_NEAR(yawOf(sim.state().R_W_B), yaw, 0.02);
    EXPECT_LT(drift, 0.05) << "a yaw step must not throw the vehicle off its position";
  }
}

TEST(Quadrotor, ImpossibleCommandsSaturateWithoutNanOrInstability) {
  SimulatorConfig c;
  Simulator sim(kEmpty, c, poseAt(Vec3d(0, 0, 5)));
  sim.setReference([](double) {
    TrajectoryPoint r = hold(Vec3d(80, -60, 40));
    r.acceleration_W = Vec3d(100, 0, -50);
    r.jerk_W = Vec3d(1e4, 1e4, 0);
    return r;
  });
  const double w_max = c.vehicle.max_rotor_speed_rad_s;
  double max_tilt = 0;
  while (sim.time() < 3.0) {
    sim.step();
    const VehicleState s = sim.state();
    ASSERT_TRUE(s.position_W.allFinite() && s.velocity_W.allFinite() && s.R_W_B.allFinite());
    ASSERT_LE(sim.rotorSpeeds().maxCoeff(), w_max + 1e-9);
    ASSERT_GE(sim.rotorSpeeds().minCoeff(), 0.0);
    max_tilt = std::max(max_tilt, std::acos(std::clamp(s.R_W_B(2, 2), -1.0, 1.0)));
  }
  // The commanded tilt limit holds for the attitude too (a little overshoot allowed).
  EXPECT_LT(max_tilt * 180 / M_PI, c.controller.max_tilt_deg + 5.0) << "never flips";
  // Back to a reachable setpoint (where it was when released, now tens of metres behind it
  // at high speed): it brakes, returns and holds.
  const Vec3d here = sim.state().position_W;
  EXPECT_GT(sim.state().velocity_W.norm(), 10.0);
  sim.setReference([=](double) { return hold(here); });
  sim.advanceTo(sim.time() + 60.0);
  EXPECT_LT(sim.state().velocity_W.norm(), 0.05);
  EXPECT_LT((sim.state().position_W - here).norm(), 0.05);
  EXPECT_EQ(sim.numericalWarnings(), 0);
  // A NaN reference is held level, not propagated.
  sim.setReference([](double) { return hold(Vec3d(std::nan(""), 0, 0)); });
  sim.advanceTo(sim.time() + 1.0);
  EXPECT_TRUE(sim.state().position_W.allFinite());
}

Scene wallScene() {
  return test::sceneOf("wall",
                       {test::boxObject("floor", SemanticClass::kFloor, Vec3d(-5, -5, -0.1),
                                        Vec3d(5, 5, 0)),
                        test::boxObject("wall", SemanticClass::kWall, Vec3d(2.0, 0.15, 0),
                                        Vec3d(2.2, 2.0, 2.5))},
                       Vec3d(-5, -5, -1), Vec3d(5, 5, 3));
}

ReferenceFunction straightAt(double y, double speed) {
  return [=](double t) {
    TrajectoryPoint r;
    const double ramp = speed;  // accelerate at 1 m/s^2
    const double x = t < ramp ? 0.5 * t * t : 0.5 * ramp * ramp + speed * (t - ramp);
    r.position_W = Vec3d(x, y, 1.0);
    r.velocity_W = Vec3d(t < ramp ? t : speed, 0, 0);
    r.acceleration_W = Vec3d(t < ramp ? 1.0 : 0.0, 0, 0);
    return r;
  };
}

TEST(Quadrotor, FlightIntoAWallGivesExactlyOneCollisionEvent) {
  const Scene scene = wallScene();
  for (CollisionPolicy policy : {CollisionPolicy::kContinue, CollisionPolicy::kStop}) {
    SimulatorConfig c;
    c.collision_policy = policy;
    Simulator sim(scene, c, poseAt(Vec3d(0, 1.0, 1.0)));
    sim.setReference(straightAt(1.0, 1.0));
    sim.advanceTo(6.0);
    ASSERT_EQ(sim.collisions().size(), 1u);
    const CollisionEvent& e = sim.collisions()[0];
    EXPECT_EQ(e.object_id, 1);
    EXPECT_EQ(e.semantic_class, SemanticClass::kWall);
    EXPECT_NEAR(e.position_W.x(), 2.0 - c.vehicle.collision_radius_m, 0.02);
    EXPECT_NEAR(e.position_W.y(), 1.0, 0.02);
    EXPECT_GT(e.speed_mps, 0.5);
    EXPECT_EQ(sim.stopped(), policy == CollisionPolicy::kStop);
    if (policy == CollisionPolicy::kStop) {
      EXPECT_NEAR(sim.time(), e.time_s, 1e-9);
    }
  }
}

TEST(Quadrotor, PassingFiveCentimetresClearGivesNoCollision) {
  const Scene scene = wallScene();
  // Wall face at y = 0.15, sphere radius 0.1: centre at y = 0 leaves 5 cm.
  Simulator sim(scene, SimulatorConfig{}, poseAt(Vec3d(0, 0.0, 1.0)));
  sim.setReference(straightAt(0.0, 1.0));
  sim.advanceTo(5.0);
  EXPECT_GT(sim.state().position_W.x(), 2.5) << "it flew past the wall";
  EXPECT_TRUE(sim.collisions().empty());
  EXPECT_FALSE(sim.stopped());
}

TEST(Quadrotor, TwoRunsAreBitIdentical) {
  const Scene scene = wallScene();
  auto run = [&] {
    SimulatorConfig c;
    c.collision_policy = CollisionPolicy::kContinue;
    Simulator sim(scene, c, poseAt(Vec3d(0, 1.0, 1.0), 0.3));
    sim.setReference(straightAt(1.0, 1.5));
    std::vector<double> trace;
    while (sim.time() < 4.0) {
      sim.step();
      const VehicleState s = sim.state();
      trace.insert(trace.end(), s.position_W.data(), s.position_W.data() + 3);
      trace.insert(trace.end(), s.R_W_B.data(), s.R_W_B.data() + 9);
    }
    return trace;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

TEST(QuadrotorConfig, NonPhysicalParametersAreNamed) {
  auto message = [](QuadrotorConfig q) {
    try {
      q.validate("vehicle");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  QuadrotorConfig q;
  q.mass_kg = 0;
  EXPECT_NE(message(q).find("vehicle.mass_kg"), std::string::npos);
  q = QuadrotorConfig{};
  q.motor_time_constant_up_s = -0.01;
  EXPECT_NE(message(q).find("vehicle.motor_time_constant_up_s"), std::string::npos);
  q = QuadrotorConfig{};
  q.max_rotor_speed_rad_s = 500;  // 4 * k_f * 500^2 = 8.5 N < m g
  EXPECT_NE(message(q).find("thrust-to-weight ratio"), std::string::npos) << message(q);
  q = QuadrotorConfig{};
  EXPECT_EQ(message(q), "");
  EXPECT_NEAR(q.thrustToWeight(), 2.3, 0.05);
}

}  // namespace
}  // namespace foresight
