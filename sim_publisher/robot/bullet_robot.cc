#include "sim_publisher/robot/bullet_robot.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "sim_publisher/robot/kinematics.h"

namespace vpf::sim {
namespace {

btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

btQuaternion to_bt_rotation(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}

// Bullet wants principal moments in the link frame; our URDFs give diagonal tensors (any
// off-diagonal terms are dropped). A floor keeps a massless link from making the solver singular.
btVector3 principal_moments(const LinkInertial& in) {
  const Eigen::Vector3d d = in.inertia_kgm2.diagonal().cwiseMax(1e-6);
  return to_bt(d);
}

}  // namespace

struct BulletRobot::World {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::unique_ptr<btMultiBody> body;
  // Colliders that collide with nothing: Bullet only solves a multibody's constraints (the
  // motors) inside a simulation island, and islands are made of colliders.
  btSphereShape collider_shape{btScalar(0.01)};
  std::array<std::unique_ptr<btMultiBodyLinkCollider>, kRobotDof + 1> colliders;  // [0] = base
  std::array<std::unique_ptr<btMultiBodyJointMotor>, kRobotDof> motors;

  ~World() {
    for (auto& motor : motors)
      if (motor) world.removeMultiBodyConstraint(motor.get());
    for (auto& collider : colliders)
      if (collider) world.removeCollisionObject(collider.get());
    if (body) world.removeMultiBody(body.get());
  }

  void add_collider(int link) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), link);
    collider->setCollisionShape(&collider_shape);
    world.addCollisionObject(collider.get(), /*group=*/1, /*mask=*/0);
    if (link < 0)
      body->setBaseCollider(collider.get());
    else
      body->getLink(link).m_collider = collider.get();
    colliders[link + 1] = std::move(collider);
  }
};

BulletRobot::BulletRobot(const RobotModel& model, const RobotPlacement& placement, const PhysicsConfig& config)
    : model_(model), placement_(placement), config_(config), world_(std::make_unique<World>()) {
  if (!(config.control_step_s > 0.0) || config.substeps < 1)
    throw std::invalid_argument("PhysicsConfig: control_step_s must be > 0 and substeps >= 1");
  const double dt_s = config.control_step_s / config.substeps;
  world_->world.setGravity(btVector3(0, 0, btScalar(-config.gravity_m_s2)));
  world_->world.getSolverInfo().m_numIterations = config.solver_iterations;

  // Bullet link frames sit at each link's COM with the axes of our joint frame, so the
  // joint-to-joint offset becomes "parent COM → pivot" (parent axes) and "pivot → COM".
  const LinkInertial& base = model.base_inertial;
  auto body = std::make_unique<btMultiBody>(kRobotDof, btScalar(std::max(base.mass_kg, 1.0)), principal_moments(base),
                                            /*fixedBase=*/true,
                                            /*canSleep=*/false);
  btTransform base_tf;
  base_tf.setOrigin(to_bt(Eigen::Vector3d(placement.base_in_workbench.translation())));
  base_tf.setRotation(to_bt_rotation(placement.base_in_workbench.linear()));
  body->setBaseWorldTransform(base_tf);  // base frame = robot base frame (its COM is irrelevant)
  Eigen::Vector3d parent_com = Eigen::Vector3d::Zero();
  for (int i = 0; i < kRobotDof; ++i) {
    const RobotJoint& joint = model.joints[i];
    const LinkInertial& link = joint.child_inertial;
    body->setupRevolute(i, btScalar(std::max(link.mass_kg, 1e-3)), principal_moments(link), i - 1,
                        to_bt_rotation(joint.origin.linear().transpose()), to_bt(joint.axis),
                        to_bt(Eigen::Vector3d(joint.origin.translation() - parent_com)), to_bt(link.com_m),
                        /*disableParentCollision=*/true);
    parent_com = link.com_m;
  }
  body->finalizeMultiDof();
  body->setLinearDamping(0);
  body->setAngularDamping(0);
  body->setHasSelfCollision(false);
  world_->world.addMultiBody(body.get());
  world_->body = std::move(body);
  for (int link = -1; link < kRobotDof; ++link) world_->add_collider(link);

  for (int i = 0; i < kRobotDof; ++i) {
    const btScalar max_impulse = btScalar(model.joints[i].max_effort_nm * dt_s);
    auto motor = std::make_unique<btMultiBodyJointMotor>(world_->body.get(), i, 0, btScalar(0), max_impulse);
    world_->world.addMultiBodyConstraint(motor.get());
    world_->motors[i] = std::move(motor);
  }
  reset(placement.home_q);
}

BulletRobot::~BulletRobot() = default;

void BulletRobot::reset(const JointVector& q) {
  commanded_q_ = clamp_to_limits(model_, q);
  btMultiBody& body = *world_->body;
  for (int i = 0; i < kRobotDof; ++i) {
    body.setJointPos(i, btScalar(commanded_q_[i]));
    body.setJointVel(i, 0);
    world_->motors[i]->setPositionTarget(btScalar(commanded_q_[i]), btScalar(config_.servo_position_gain));
    world_->motors[i]->setVelocityTarget(0, 1);
  }
  body.clearForcesAndTorques();
  torque_nm_.setZero();
}

void BulletRobot::step(const JointVector& q_target) {
  const int n = config_.substeps;
  const double dt_s = config_.control_step_s / n;
  // Rate-limit the whole move uniformly so no axis exceeds its speed.
  JointVector delta = clamp_to_limits(model_, q_target) - commanded_q_;
  const JointVector max_delta = model_.max_velocities_rad_s() * config_.control_step_s;
  const double overspeed = (delta.cwiseAbs().array() / max_delta.array()).maxCoeff();
  if (overspeed > 1.0) delta /= overspeed;
  const JointVector velocity_rad_s = delta / config_.control_step_s;
  const JointVector start_q = commanded_q_;

  JointVector impulse_sum = JointVector::Zero();
  for (int k = 0; k < n; ++k) {
    // Reference at the start of this sub-step plus its velocity: the motor then aims for
    // the reference at the end of the sub-step (Bullet's motor: v = kp·Δq/dt + v_target).
    const JointVector reference_q = start_q + delta * (double(k) / n);
    for (int i = 0; i < kRobotDof; ++i) {
      world_->motors[i]->setPositionTarget(btScalar(reference_q[i]), btScalar(config_.servo_position_gain));
      world_->motors[i]->setVelocityTarget(btScalar(velocity_rad_s[i]), 1);
    }
    world_->world.stepSimulation(btScalar(dt_s), 0, btScalar(dt_s));
    for (int i = 0; i < kRobotDof; ++i) impulse_sum[i] += world_->motors[i]->getAppliedImpulse(0);
  }
  commanded_q_ = start_q + delta;
  torque_nm_ = impulse_sum / (n * dt_s);
  time_s_ += config_.control_step_s;
}

JointState BulletRobot::state() const {
  JointState s;
  const btMultiBody& body = *world_->body;
  for (int i = 0; i < kRobotDof; ++i) {
    s.position_rad[i] = body.getJointPos(i);
    s.velocity_rad_s[i] = body.getJointVel(i);
  }
  s.torque_nm = torque_nm_;
  return s;
}

Eigen::Isometry3d BulletRobot::tcp_in_workbench() const {
  return placement_.base_in_workbench * forward_kinematics(model_, state().position_rad);
}

}  // namespace vpf::sim
