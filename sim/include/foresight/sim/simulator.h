#pragma once
/// The vehicle flying in the Bullet world built from a Scene (DESIGN.md §4): one fixed physics
/// step, the SE(3) controller in the loop, collision events against the static scene.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "foresight/common/enum_names.h"
#include "foresight/scenes/scene.h"
#include "foresight/sim/se3_controller.h"

namespace foresight {

enum class CollisionPolicy {
  kStop,      ///< the simulation stops at the first collision (the thesis)
  kContinue,  ///< collisions are counted; the body bounces off
};
inline constexpr EnumNameTable<CollisionPolicy, 2> kCollisionPolicyNames = {
    {{CollisionPolicy::kStop, "stop"}, {CollisionPolicy::kContinue, "continue"}}};

struct SimulatorConfig {
  double physics_dt_s = 0.002;
  CollisionPolicy collision_policy = CollisionPolicy::kStop;
  /// A new contact with an object touched less than this long ago continues that collision
  /// (a vehicle bouncing along a wall crashed once, not once per bounce).
  double collision_debounce_s = 0.5;
  QuadrotorConfig vehicle;
  Se3ControllerConfig controller;

  void validate(const std::string& prefix) const;
};

/// A contact of the vehicle's collision sphere with the scene that began at `time_s`: one
/// event per onset of penetration with an object (debounced), not one per step of contact.
struct CollisionEvent {
  double time_s = 0.0;
  Vec3d position_W = Vec3d::Zero();  ///< vehicle centre
  double speed_mps = 0.0;
  int object_id = -1;
  SemanticClass semantic_class = SemanticClass::kEmpty;
};

/// Reference trajectory: the time-parametrised setpoint the controller tracks.
using ReferenceFunction = std::function<TrajectoryPoint(double time_s)>;

class Simulator {
 public:
  /// Builds the Bullet world: each scene object a static triangle-mesh body tagged with its
  /// index, the vehicle a dynamic sphere at `T_W_B0`, at rest with the rotors at hover speed.
  Simulator(const Scene& scene, const SimulatorConfig& config, const Transform& T_W_B0);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// The reference to track from now on; without one the vehicle holds its start pose.
  void setReference(ReferenceFunction reference);
  /// Rotor speed commands bypassing the controller (tests: free fall, open-loop thrust).
  void setOpenLoopRotorSpeeds(const Eigen::Vector4d& w_cmd);

  /// One physics step. Does nothing once stopped (collision with policy kStop).
  void step();
  /// Steps until `time_s` (simulated) or until stopped.
  void advanceTo(double time_s);

  double time() const { return time_s_; }
  bool stopped() const { return stopped_; }
  /// Vehicle state at the current step (velocity at the step, not Bullet's half step).
  VehicleState state() const;
  Transform T_W_B() const;
  const Eigen::Vector4d& rotorSpeeds() const { return rotor_speeds_; }
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }
  /// Indices of the scene objects the vehicle's collision sphere penetrates where it stands now
  /// (a contact test, no step): an episode whose start pose touches geometry is refused.
  std::vector<int> objectsTouchingVehicle() const;
  /// Steps in which the controller or physics produced a non-finite value (then held level).
  int numericalWarnings() const { return numerical_warnings_; }
  const SimulatorConfig& config() const { return config_; }

 private:
  struct World;
  SimulatorConfig config_;
  std::unique_ptr<World> world_;
  std::vector<SemanticClass> object_classes_;
  Se3Controller controller_;
  RotorMixer mixer_;
  ReferenceFunction reference_;
  bool open_loop_ = false;
  Eigen::Vector4d open_loop_cmd_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d rotor_speeds_ = Eigen::Vector4d::Zero();
  Vec3d last_accel_W_ = Vec3d::Zero();
  bool primed_ = false;
  double time_s_ = 0.0;
  int64_t steps_ = 0;
  bool stopped_ = false;
  std::vector<int> in_contact_;
  std::map<int, double> last_contact_s_;
  std::vector<CollisionEvent> collisions_;
  int numerical_warnings_ = 0;
  Transform T_W_B0_;
};

}  // namespace foresight
