#include "foresight/sim/simulator.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "foresight/common/check.h"

namespace foresight {

void SimulatorConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".physics_dt_s", physics_dt_s, 1e-4, 0.01);
  requireInRange(prefix + ".collision_debounce_s", collision_debounce_s, 0.0, 10.0);
  vehicle.validate(prefix + ".vehicle");
  controller.validate(prefix + ".controller");
}

struct Simulator::World {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::unique_ptr<btSphereShape> vehicle_shape;
  std::unique_ptr<btRigidBody> vehicle;

  ~World() {
    if (vehicle) world.removeRigidBody(vehicle.get());
    for (auto& b : statics) world.removeRigidBody(b.get());
  }
};

namespace {

btVector3 bt(const Vec3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }
Vec3d eig(const btVector3& v) { return Vec3d(v.x(), v.y(), v.z()); }

}  // namespace

Simulator::Simulator(const Scene& scene, const SimulatorConfig& config, const Transform& T_W_B0)
    : config_(config),
      world_(std::make_unique<World>()),
      controller_(config.vehicle, config.controller),
      mixer_(config.vehicle),
      T_W_B0_(T_W_B0) {
  config_.validate("simulator");
  World& w = *world_;
  w.world.setGravity(btVector3(0, 0, btScalar(-kGravityMps2)));
  // Bullet recomputes every body's AABB each step by default; the scene's bodies are static
  // (one per object: hundreds in a large home), so only the vehicle's can change. Static and
  // inactive bodies keep the AABB they were added with: the same pairs, the same steps.
  w.world.setForceUpdateAllAabbs(false);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    auto mesh = std::make_unique<btTriangleMesh>();
    for (const auto& t : o.mesh.triangles) {
      mesh->addTriangle(bt(o.mesh.vertices[t[0]].cast<double>()),
                        bt(o.mesh.vertices[t[1]].cast<double>()),
                        bt(o.mesh.vertices[t[2]].cast<double>()), false);
    }
    auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(int(i));
    w.world.addRigidBody(body.get());
    w.meshes.push_back(std::move(mesh));
    w.shapes.push_back(std::move(shape));
    w.statics.push_back(std::move(body));
    object_classes_.push_back(o.semantic_class);
  }
  const QuadrotorConfig& q = config_.vehicle;
  w.vehicle_shape = std::make_unique<btSphereShape>(btScalar(q.collision_radius_m));
  btTransform start;
  start.setOrigin(bt(T_W_B0.translation()));
  const Quatd qr(T_W_B0.linear());
  start.setRotation(btQuaternion(btScalar(qr.x()), btScalar(qr.y()), btScalar(qr.z()), btScalar(qr.w())));
  auto* motion = new btDefaultMotionState(start);
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(q.mass_kg), motion, w.vehicle_shape.get(),
                                                bt(q.inertia_kgm2));
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  info.m_friction = btScalar(0.3);
  info.m_restitution = btScalar(0.2);
  w.vehicle = std::make_unique<btRigidBody>(info);
  w.vehicle->setUserIndex(-1);
  w.vehicle->setActivationState(DISABLE_DEACTIVATION);
  // Bullet leaves out the gyroscopic term unless asked; the rigid body needs w x Jw.
  w.vehicle->setFlags(w.vehicle->getFlags() | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  w.world.addRigidBody(w.vehicle.get());
  // Start at hover speed so that the first steps are not a drop.
  const double hover = std::sqrt(q.mass_kg * kGravityMps2 / (4 * q.thrust_coefficient));
  rotor_speeds_.setConstant(hover);
}

Simulator::~Simulator() {
  if (world_ && world_->vehicle) delete world_->vehicle->getMotionState();
}

void Simulator::setReference(ReferenceFunction reference) {
  reference_ = std::move(reference);
  open_loop_ = false;
}

void Simulator::setOpenLoopRotorSpeeds(const Eigen::Vector4d& w_cmd) {
  open_loop_ = true;
  open_loop_cmd_ = w_cmd;
}

Transform Simulator::T_W_B() const {
  const btTransform& t = world_->vehicle->getWorldTransform();
  Transform T = Transform::Identity();
  const btQuaternion r = t.getRotation();
  T.linear() = Quatd(r.w(), r.x(), r.y(), r.z()).normalized().toRotationMatrix();
  T.translation() = eig(t.getOrigin());
  return T;
}

VehicleState Simulator::state() const {
  VehicleState s;
  const Transform T = T_W_B();
  s.position_W = T.translation();
  s.R_W_B = T.linear();
  // Bullet's velocity is the mid-step one (see step()); the state is at the step.
  s.velocity_W = eig(world_->vehicle->getLinearVelocity()) + 0.5 * config_.physics_dt_s * last_accel_W_;
  s.angular_velocity_B = s.R_W_B.transpose() * eig(world_->vehicle->getAngularVelocity());
  return s;
}

void Simulator::step() {
  if (stopped_) return;
  const double dt = config_.physics_dt_s;
  const QuadrotorConfig& q = config_.vehicle;
  const VehicleState s = state();

  Eigen::Vector4d cmd = open_loop_cmd_;
  if (!open_loop_) {
    TrajectoryPoint ref;
    if (reference_) {
      ref = reference_(time_s_);
    } else {
      ref.position_W = T_W_B0_.translation();
      const Mat3d R0 = T_W_B0_.linear();
      ref.yaw_rad = std::atan2(R0(1, 0), R0(0, 0));
    }
    cmd = controller_.compute(s, ref, rotor_speeds_).rotor_speed_cmd;
  }
  if (!cmd.allFinite()) {
    ++numerical_warnings_;
    cmd = rotor_speeds_;
  }
  rotor_speeds_ = stepMotors(q, rotor_speeds_, cmd, dt);

  // Forces and torques from the rotors, re-applied every step (Bullet clears them).
  const Eigen::Vector4d f = q.thrust_coefficient * rotor_speeds_.cwiseProduct(rotor_speeds_);
  const Eigen::Vector4d wrench = mixer_.wrench(f);
  const Mat3d& R = s.R_W_B;
  const Mat3d P = R * Eigen::Vector3d(1, 1, 0).asDiagonal() * R.transpose();
  const Vec3d drag_W = -q.rotor_drag_coefficient * rotor_speeds_.sum() * (P * s.velocity_W);
  const Vec3d force_W = R * Vec3d(0, 0, wrench[0]) + drag_W;
  const Vec3d torque_W = R * wrench.tail<3>();
  const Vec3d accel_W = force_W / q.mass_kg - kGravityMps2 * Vec3d::UnitZ();
  btRigidBody& body = *world_->vehicle;
  if (!primed_) {
    // Leapfrog start: Bullet updates v then x with the new v, so it integrates positions with
    // the velocity at the end of the step. Starting it half a step back makes its velocity the
    // mid-step one, and positions exact for constant acceleration (free fall: g t^2 / 2 to
    // rounding) instead of off by g dt t / 2 (1 cm after 1 s at 2 ms).
    body.setLinearVelocity(body.getLinearVelocity() - bt(0.5 * dt * accel_W));
    primed_ = true;
  }
  last_accel_W_ = accel_W;
  body.applyCentralForce(bt(force_W));
  body.applyTorque(bt(torque_W));
  world_->world.stepSimulation(btScalar(dt), 0, btScalar(dt));
  ++steps_;
  time_s_ = double(steps_) * dt;

  if (!eig(body.getWorldTransform().getOrigin()).allFinite()) ++numerical_warnings_;

  // Collisions: penetrating contact points between the vehicle and a static object.
  std::vector<int> touching;
  btDispatcher* d = world_->world.getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* mf = d->getManifoldByIndexInternal(m);
    const btCollisionObject* a = mf->getBody0();
    const btCollisionObject* b = mf->getBody1();
    const btCollisionObject* other = a == &body ? b : (b == &body ? a : nullptr);
    if (!other) continue;
    for (int p = 0; p < mf->getNumContacts(); ++p) {
      if (mf->getContactPoint(p).getDistance() < 0) {
        touching.push_back(other->getUserIndex());
        break;
      }
    }
  }
  std::sort(touching.begin(), touching.end());
  touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
  for (int id : touching) {
    if (std::binary_search(in_contact_.begin(), in_contact_.end(), id)) continue;
    // Bouncing along the same object within the debounce time continues the same collision.
    auto last = last_contact_s_.find(id);
    const bool recent = last != last_contact_s_.end() &&
                        time_s_ - last->second < config_.collision_debounce_s;
    if (recent) continue;
    const VehicleState now = state();
    CollisionEvent e;
    e.time_s = time_s_;
    e.position_W = now.position_W;
    e.speed_mps = s.velocity_W.norm();
    e.object_id = id;
    e.semantic_class = id >= 0 && size_t(id) < object_classes_.size() ? object_classes_[size_t(id)]
                                                                      : SemanticClass::kEmpty;
    collisions_.push_back(e);
    if (config_.collision_policy == CollisionPolicy::kStop) stopped_ = true;
  }
  for (int id : touching) last_contact_s_[id] = time_s_;
  in_contact_ = std::move(touching);
}

std::vector<int> Simulator::objectsTouchingVehicle() const {
  struct Touching : btCollisionWorld::ContactResultCallback {
    const btCollisionObject* vehicle = nullptr;
    std::vector<int> ids;
    btScalar addSingleResult(btManifoldPoint& p, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      if (p.getDistance() < 0) {
        const btCollisionObject* other =
            a->getCollisionObject() == vehicle ? b->getCollisionObject() : a->getCollisionObject();
        ids.push_back(other->getUserIndex());
      }
      return 0;
    }
  } cb;
  cb.vehicle = world_->vehicle.get();
  world_->world.contactTest(world_->vehicle.get(), cb);
  std::sort(cb.ids.begin(), cb.ids.end());
  cb.ids.erase(std::unique(cb.ids.begin(), cb.ids.end()), cb.ids.end());
  return cb.ids;
}

void Simulator::advanceTo(double t) {
  while (!stopped_ && time_s_ + 0.5 * config_.physics_dt_s < t) step();
}

}  // namespace foresight
