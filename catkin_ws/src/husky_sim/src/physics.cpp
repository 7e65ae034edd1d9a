#include "husky_sim/physics.hpp"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

namespace husky_sim {

namespace {

constexpr double kGravity = 9.81;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

struct Physics::Impl {
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  std::unique_ptr<btCompoundShape> robot_shape;
  std::unique_ptr<btDefaultMotionState> robot_motion;
  std::unique_ptr<btRigidBody> robot;

  ~Impl() { clear(); }
  void clear() {
    if (dynamics) {
      if (robot) dynamics->removeRigidBody(robot.get());
      for (auto& o : statics) dynamics->removeCollisionObject(o.get());
    }
    robot.reset();
    robot_motion.reset();
    robot_shape.reset();
    statics.clear();
    shapes.clear();
    dynamics.reset();
    solver.reset();
    broadphase.reset();
    dispatcher.reset();
    configuration.reset();
  }
};

Physics::Physics(const World& world, const HuskySpec& husky, double rate_hz)
    : world_(world), husky_(husky), dt_(1.0 / rate_hz), impl_(std::make_unique<Impl>()) {
  reset(Eigen::Vector2d::Zero(), 0.0);
}

Physics::~Physics() = default;

void Physics::reset(const Eigen::Vector2d& position, double yaw) {
  Impl& m = *impl_;
  m.clear();
  m.configuration = std::make_unique<btDefaultCollisionConfiguration>();
  m.dispatcher = std::make_unique<btCollisionDispatcher>(m.configuration.get());
  m.broadphase = std::make_unique<btDbvtBroadphase>();
  m.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  m.dynamics = std::make_unique<btDiscreteDynamicsWorld>(m.dispatcher.get(), m.broadphase.get(),
                                                         m.solver.get(), m.configuration.get());
  m.dynamics->setGravity(btVector3(0, 0, -kGravity));

  // Terrain: Bullet centres the heightfield on its AABB, so shift it back.
  const Terrain& t = world_.terrain();
  auto terrain = std::make_unique<btHeightfieldTerrainShape>(
      t.samplesX(), t.samplesY(), t.heights().data(), 1.0, t.minHeight() - 0.5, t.maxHeight() + 0.5,
      2, PHY_FLOAT, false);
  terrain->setLocalScaling(btVector3(t.resolution(), t.resolution(), 1.0));
  auto ground = std::make_unique<btCollisionObject>();
  btTransform ground_pose;
  ground_pose.setIdentity();
  const Eigen::Vector2d centre =
      t.origin() + 0.5 * t.resolution() * Eigen::Vector2d(t.samplesX() - 1, t.samplesY() - 1);
  ground_pose.setOrigin(btVector3(centre.x(), centre.y(), 0.5 * (t.minHeight() + t.maxHeight())));
  ground->setWorldTransform(ground_pose);
  ground->setCollisionShape(terrain.get());
  ground->setFriction(1.0);
  ground->setUserIndex(-1);  // not an obstacle
  m.dynamics->addCollisionObject(ground.get());
  m.shapes.push_back(std::move(terrain));
  m.statics.push_back(std::move(ground));

  // Rigid parts as static convex shapes.
  const auto& prims = world_.primitives();
  for (int k = 0; k < static_cast<int>(prims.size()); ++k) {
    const Primitive& p = prims[k];
    if (!p.rigid) continue;
    std::unique_ptr<btCollisionShape> shape;
    switch (p.shape) {
      case Shape::Box:
        shape =
            std::make_unique<btBoxShape>(btVector3(0.5 * p.length, 0.5 * p.width, 0.5 * p.height));
        break;
      case Shape::Cylinder:
        shape = std::make_unique<btCylinderShapeZ>(btVector3(p.radius, p.radius, 0.5 * p.height));
        break;
      case Shape::Cone:
        shape = std::make_unique<btConeShapeZ>(p.radius, p.height);
        break;
      case Shape::Sphere: {
        const btVector3 origin(0, 0, 0);
        const btScalar unit = 1.0;
        auto ellipsoid = std::make_unique<btMultiSphereShape>(&origin, &unit, 1);
        ellipsoid->setLocalScaling(btVector3(p.radius, p.radius, 0.5 * p.height));
        shape = std::move(ellipsoid);
        break;
      }
    }
    auto object = std::make_unique<btCollisionObject>();
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(btVector3(p.base.x(), p.base.y(), p.base.z() + 0.5 * p.height));
    pose.setRotation(btQuaternion(btVector3(0, 0, 1), p.yaw));
    object->setWorldTransform(pose);
    object->setCollisionShape(shape.get());
    object->setFriction(0.6);
    object->setUserIndex(k);
    m.dynamics->addCollisionObject(object.get());
    m.shapes.push_back(std::move(shape));
    m.statics.push_back(std::move(object));
  }

  // The Husky: chassis box and four wheel spheres. base_link is at wheel-axle
  // height; the body's origin is its centre of mass, com_height above it. Its
  // friction is zero: all traction comes from the servo in step(), which plays
  // the role of the wheels.
  const HuskySpec& h = husky_;
  m.robot_shape = std::make_unique<btCompoundShape>();
  auto chassis =
      std::make_unique<btBoxShape>(btVector3(0.5 * h.length, 0.5 * h.width, 0.5 * h.height));
  btTransform local;
  local.setIdentity();
  local.setOrigin(
      btVector3(0, 0, h.ground_clearance - h.wheel_radius + 0.5 * h.height - h.com_height));
  m.robot_shape->addChildShape(local, chassis.get());
  m.shapes.push_back(std::move(chassis));
  for (int sx = -1; sx <= 1; sx += 2) {
    for (int sy = -1; sy <= 1; sy += 2) {
      auto wheel = std::make_unique<btSphereShape>(h.wheel_radius);
      local.setOrigin(btVector3(0.5 * sx * h.wheelbase, 0.5 * sy * h.track, -h.com_height));
      m.robot_shape->addChildShape(local, wheel.get());
      m.shapes.push_back(std::move(wheel));
    }
  }
  btVector3 inertia;
  // Inertia of a solid box of the whole footprint, a fair stand-in for the A200.
  btBoxShape(btVector3(0.5 * h.length, 0.5 * h.width, 0.5 * (h.height + h.wheel_radius)))
      .calculateLocalInertia(h.mass, inertia);
  const Eigen::Vector3d n = world_.terrain().normal(position.x(), position.y());
  const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n);
  const Eigen::Quaterniond q =
      tilt * Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  btTransform start;
  start.setIdentity();
  start.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  const Eigen::Vector3d base(
      position.x(), position.y(),
      world_.terrain().height(position.x(), position.y()) + h.wheel_radius / n.z() + 0.005);
  start.setOrigin(bt(base + q * Eigen::Vector3d(0, 0, h.com_height)));
  m.robot_motion = std::make_unique<btDefaultMotionState>(start);
  btRigidBody::btRigidBodyConstructionInfo info(h.mass, m.robot_motion.get(), m.robot_shape.get(),
                                                inertia);
  info.m_friction = 0.0;
  info.m_restitution = 0.0;
  m.robot = std::make_unique<btRigidBody>(info);
  m.robot->setActivationState(DISABLE_DEACTIVATION);
  m.robot->setUserIndex(-100);
  m.dynamics->addRigidBody(m.robot.get());
  v_ = w_ = 0.0;
  contacts_.clear();
}

void Physics::step(double v_cmd, double w_cmd) {
  Impl& m = *impl_;
  btRigidBody& body = *m.robot;
  const btTransform& tf = body.getWorldTransform();
  const Eigen::Matrix3d R = [&] {
    const btMatrix3x3& b = tf.getBasis();
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = b[i][j];
    return r;
  }();
  const Eigen::Vector3d position = eig(tf.getOrigin()) - husky_.com_height * R.col(2);  // base_link
  const Eigen::Vector3d x = R.col(0), y = R.col(1), z = R.col(2);

  // A non-finite command is no command: NaN would pass std::clamp and poison the body
  // (then every ray cast from it). The node warns about it; here it stops the robot.
  if (!std::isfinite(v_cmd)) v_cmd = 0.0;
  if (!std::isfinite(w_cmd)) w_cmd = 0.0;
  // Command limits: speed (scaled down inside slowing vegetation), then acceleration.
  const double speed_limit =
      husky_.max_speed * world_.speedFactor(position.head<2>(), 0.5 * husky_.width);
  v_ = approach(v_, std::clamp(v_cmd, -speed_limit, speed_limit), husky_.max_acceleration * dt_);
  v_ = std::clamp(v_, -speed_limit, speed_limit);
  w_ = approach(w_, std::clamp(w_cmd, -husky_.max_yaw_rate, husky_.max_yaw_rate),
                husky_.max_yaw_acceleration * dt_);

  // Traction only with the wheels on the ground, limited by friction.
  const double clearance = position.z() - world_.terrain().height(position.x(), position.y());
  const bool grounded = clearance < husky_.wheel_radius + 0.05 && z.z() > 0.2;
  if (grounded) {
    const Eigen::Vector3d vel = eig(body.getLinearVelocity());
    const Eigen::Vector3d omega = eig(body.getAngularVelocity());
    const double max_impulse = husky_.traction * husky_.mass * kGravity * z.z() * dt_;
    // Planar (body x-y) velocity error: forward to v_, sideways to 0 (skid steer does not slip).
    Eigen::Vector3d impulse = husky_.mass * ((v_ - vel.dot(x)) * x - vel.dot(y) * y);
    if (impulse.norm() > max_impulse) impulse *= max_impulse / impulse.norm();
    body.applyCentralImpulse(bt(impulse));
    // Yaw: the wheels' friction torque about the body's z axis, limited the same way
    // with a lever of half the skid-steer track.
    const double izz = 1.0 / body.getInvInertiaDiagLocal().z();
    const double max_angular = max_impulse * 0.5 * husky_.track;
    const double angular = std::clamp(izz * (w_ - omega.dot(z)), -max_angular, max_angular);
    body.applyTorqueImpulse(bt(angular * z));
  }
  m.dynamics->stepSimulation(dt_, 0);

  contacts_.clear();
  const int manifolds = m.dispatcher->getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* manifold = m.dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const btCollisionObject* other = a == m.robot.get() ? b : (b == m.robot.get() ? a : nullptr);
    if (!other || other->getUserIndex() < 0) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      if (manifold->getContactPoint(c).getDistance() < 0.01) {
        contacts_.push_back(other->getUserIndex());
        break;
      }
    }
  }
}

RobotState Physics::state() const {
  const btRigidBody& body = *impl_->robot;
  const btTransform& tf = body.getWorldTransform();
  RobotState s;
  const btQuaternion q = tf.getRotation();
  s.pose = Eigen::Isometry3d::Identity();
  s.pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  s.pose.translation() = eig(tf.getOrigin()) - husky_.com_height * s.pose.linear().col(2);
  // Velocity of base_link: the centre of mass's less the lever's.
  s.linear_velocity =
      eig(body.getLinearVelocity()) -
      eig(body.getAngularVelocity()).cross(husky_.com_height * s.pose.linear().col(2));
  s.angular_velocity = eig(body.getAngularVelocity());
  const Eigen::Matrix3d& R = s.pose.linear();
  s.yaw = std::atan2(R(1, 0), R(0, 0));
  s.pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  s.roll = std::atan2(R(2, 1), R(2, 2));
  s.forward_speed = s.linear_velocity.dot(R.col(0));
  s.yaw_rate = s.angular_velocity.dot(R.col(2));
  const Eigen::Vector3d p = s.pose.translation();
  s.on_ground = p.z() - world_.terrain().height(p.x(), p.y()) < husky_.wheel_radius + 0.05;
  return s;
}

}  // namespace husky_sim
