#include "bullet_sim/physics_world.h"

#include "bullet_helpers.h"
#include "contact_report.h"
#include "grasp_manager.h"
#include "bullet_sim/door.h"
#include "bullet_sim/rigid_object.h"
#include "bullet_sim/robot_model.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <list>
#include <stdexcept>

namespace bullet_sim {
namespace {
// A world object: either one rigid body or an articulated door.
struct SimObject {
  ObjectDescription description;
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<btMotionState> motion;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<VisualPart> parts;                  // relative to the body's COM frame
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // in the object frame
  std::unique_ptr<Door> door;
  std::vector<int> instance_ids;
};

// Where a service's force goes.
struct BodyRef {
  SimObject* object = nullptr;  // rigid body or door
  int door_part = 0;            // 0 panel, 1 lever
  bool robot = false;
  std::string link;  // robot link
};

struct ActiveWrench {
  BodyRef target;
  Eigen::Vector3d force, torque;
  Eigen::Vector3d local_point;  // in the body's COM frame at the time of the call
  bool at_com;
  int steps_left;
};
}  // namespace

struct PhysicsWorld::Impl {
  WorldDescription description;
  RobotConfig robot_config;
  double dt;
  double time = 0.0;

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  btStaticPlaneShape floor_shape{btVector3(0, 0, 1), 0};
  std::unique_ptr<btRigidBody> floor;

  std::unique_ptr<RobotModel> robot;
  std::unique_ptr<JointServoBank> servos;
  std::unique_ptr<GraspManager> grasps;  // its constraints reference robot and objects: destroyed first
  long steps = 0;
  std::vector<double> q, qd, tau;
  PelvisSupport support;
  Eigen::Isometry3d support_reference = Eigen::Isometry3d::Identity();
  Eigen::Vector3d support_force = Eigen::Vector3d::Zero(), support_torque = Eigen::Vector3d::Zero();

  std::list<SimObject> objects;  // list: stable addresses for BodyRef
  std::vector<InstanceInfo> instances;
  int next_instance = 1;
  int robot_instance = 0;
  std::list<ActiveWrench> wrenches;

  Impl(const WorldDescription& d, const RobotConfig& r, double step) : description(d), robot_config(r), dt(step) {
    world = std::make_unique<btMultiBodyDynamicsWorld>(&dispatcher, &broadphase, &solver, &collision_config);
    world->setGravity(btVector3(0, 0, -9.81));
    world->getSolverInfo().m_numIterations = 30;
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, &floor_shape);
    info.m_friction = 1.0;
    info.m_restitution = 0.5;
    floor = std::make_unique<btRigidBody>(info);
    // Friction anchors keep a contact point where it first touched while the friction force stays
    // inside the cone. Without them Bullet re-creates the points each step and a loaded sole
    // creeps: 1-3 cm and 2-10 deg per stance while walking, far more than real soles slip.
    floor->setCollisionFlags(floor->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    world->addRigidBody(floor.get());
    if (!r.urdf_xml.empty()) createRobot();
    for (const auto& object : d.objects) {
      std::string error;
      if (!addObject(object, &error)) throw std::runtime_error(error);
    }
  }

  ~Impl() {
    grasps.reset();
    objects.clear();
    robot.reset();
    world->removeRigidBody(floor.get());
  }

  SimObject* find(const std::string& name) {
    for (auto& o : objects)
      if (o.description.name == name) return &o;
    return nullptr;
  }

  void createRobot() {
    robot = std::make_unique<RobotModel>(robot_config.urdf_xml, robot_config.base_link, world.get());
    std::vector<std::string> names;
    std::vector<double> limits;
    for (const auto& j : robot->joints()) {
      names.push_back(j.name);
      limits.push_back(j.effort > 0 ? j.effort : 1e9);
    }
    servos = std::make_unique<JointServoBank>(names, limits);
    placeRobot(description.robot_start);
    if (!robot_config.grasp.hands.empty())
      grasps = std::make_unique<GraspManager>(world.get(), robot.get(), robot_config.grasp, dt);
    robot_instance = newInstance("robot", "", "");
  }

  // Puts the soles' midpoint at the given floor pose, joints at the home pose.
  void placeRobot(const Eigen::Isometry3d& start) {
    robot->setState(Eigen::Isometry3d::Identity(), robot_config.home_pose);
    Eigen::Vector3d soles = Eigen::Vector3d::Zero();
    int count = 0;
    for (const auto& frame : robot_config.sole_frames) {
      Eigen::Isometry3d pose;
      if (robot->framePose(frame, pose)) {
        soles += pose.translation();
        ++count;
      }
    }
    if (count > 0) soles /= count;
    // 1 mm above the floor so the first contact is gentle.
    const Eigen::Isometry3d base = start * Eigen::Translation3d(-soles + Eigen::Vector3d(0, 0, 0.001));
    robot->setState(base, robot_config.home_pose);
    support_reference = base;
  }

  bool addObject(const ObjectDescription& d, std::string* error) {
    if (d.name.empty() || d.name == "robot" || find(d.name)) {
      if (error) *error = "object name '" + d.name + "' is empty, reserved or already used";
      return false;
    }
    try {
      SimObject object;
      object.description = d;
      if (d.type == "door") {
        const DoorParameters params = DoorParameters::fromDescription(d);
        const int panel = newInstance(d.name, "panel", "door_panel");
        const int lever = newInstance(d.name, "lever", params.handleClass());
        const int frame = newInstance(d.name, "frame", "");
        object.instance_ids = {panel, lever, frame};
        object.door = std::make_unique<Door>(world.get(), params, d.pose, dt, panel, lever, frame);
      } else
        createRigid(object, makeRigidObjectSpec(d));
      objects.push_back(std::move(object));
      return true;
    } catch (const std::exception& e) {
      if (error) *error = e.what();
      return false;
    }
  }

  int newInstance(const std::string& object, const std::string& part, const std::string& class_name) {
    InstanceInfo info;
    info.id = next_instance++;
    info.object = object;
    info.part = part;
    info.class_name = class_name;
    instances.push_back(info);
    return info.id;
  }

  void createRigid(SimObject& object, const RigidObjectSpec& spec) {
    const int instance = newInstance(object.description.name, "", spec.class_name);
    object.instance_ids = {instance};
    object.com = spec.center_of_mass;
    btCollisionShape* shape = nullptr;
    btVector3 inertia(0, 0, 0);
    if (spec.parts.size() == 1 && spec.parts[0].local.translation().isApprox(spec.center_of_mass) &&
        spec.parts[0].local.linear().isIdentity()) {
      object.shapes.push_back(makeCollisionShape(spec.parts[0].shape));
      shape = object.shapes.back().get();
      inertia = toBt(primitiveInertia(spec.parts[0].shape, spec.mass));
    } else {
      auto compound = std::make_unique<btCompoundShape>();
      for (const auto& part : spec.parts) {
        object.shapes.push_back(makeCollisionShape(part.shape));
        compound->addChildShape(toBt(Eigen::Translation3d(-spec.center_of_mass) * part.local),
                                object.shapes.back().get());
      }
      if (spec.mass > 0) compound->calculateLocalInertia(spec.mass, inertia);  // bounding-box approximation
      shape = compound.get();
      object.shapes.push_back(std::move(compound));
    }
    for (auto part : spec.parts) {
      part.local = Eigen::Translation3d(-spec.center_of_mass) * part.local;
      part.instance = instance;
      object.parts.push_back(part);
    }
    object.motion = std::make_unique<btDefaultMotionState>(
        toBt(object.description.pose * Eigen::Translation3d(spec.center_of_mass)));
    btRigidBody::btRigidBodyConstructionInfo info(spec.mass, object.motion.get(), shape, inertia);
    info.m_friction = spec.friction;
    info.m_rollingFriction = spec.rolling_friction;
    info.m_spinningFriction = spec.rolling_friction;
    info.m_restitution = spec.restitution;
    object.body = std::make_unique<btRigidBody>(info);
    if (spec.mass > 0) {
      // Small fast objects (balls) must not tunnel through thin table tops or bin walls.
      object.body->setCcdMotionThreshold(0.01);
      object.body->setCcdSweptSphereRadius(0.01);
      object.body->setActivationState(DISABLE_DEACTIVATION);
    }
    world->addRigidBody(object.body.get());
  }

  // What a hand touching `other` may hold: light dynamic bodies and door levers.
  bool graspable(const btCollisionObject* other, GraspBody& body) {
    for (auto& object : objects) {
      if (object.body && object.body.get() == other) {
        const double inv_mass = object.body->getInvMass();
        if (inv_mass <= 0.0 || 1.0 / inv_mass > robot_config.grasp.max_object_mass) return false;
        body = {object.description.name, object.body.get(), nullptr, -1};
        return true;
      }
      if (object.door) {
        const auto* collider = btMultiBodyLinkCollider::upcast(other);
        if (collider && collider->m_multiBody == object.door->multiBody() && collider->m_link == 1) {
          body = {object.description.name + "/lever", nullptr, object.door->multiBody(), 1};
          return true;
        }
      }
    }
    return false;
  }

  void destroy(SimObject& object) {
    if (grasps) grasps->release(object.description.name);
    if (object.body) world->removeRigidBody(object.body.get());
    wrenches.remove_if([&](const ActiveWrench& w) { return w.target.object == &object; });
    for (int id : object.instance_ids)
      instances.erase(
          std::remove_if(instances.begin(), instances.end(), [&](const InstanceInfo& i) { return i.id == id; }),
          instances.end());
  }

  bool resolve(const std::string& name, BodyRef& ref, std::string* error) {
    ref = BodyRef();
    if (name == "robot" || name.rfind("robot/", 0) == 0) {
      if (!robot) {
        if (error) *error = "this world has no robot";
        return false;
      }
      ref.robot = true;
      ref.link = name == "robot" ? robot_config.base_link : name.substr(6);
      Eigen::Isometry3d unused;
      if (!robot->framePose(ref.link, unused)) {
        if (error) *error = "robot has no link '" + ref.link + "'";
        return false;
      }
      return true;
    }
    const auto slash = name.find('/');
    ref.object = find(name.substr(0, slash));
    if (!ref.object) {
      if (error) *error = "no object '" + name.substr(0, slash) + "'";
      return false;
    }
    if (slash != std::string::npos) {
      const std::string part = name.substr(slash + 1);
      if (!ref.object->door || (part != "panel" && part != "lever")) {
        if (error) *error = "object '" + ref.object->description.name + "' has no part '" + part + "'";
        return false;
      }
      ref.door_part = part == "lever" ? 1 : 0;
    }
    if (ref.object->body && ref.object->body->getInvMass() == 0.0) {
      if (error) *error = "object '" + name + "' is static";
      return false;
    }
    return true;
  }

  Eigen::Isometry3d comPose(const BodyRef& ref) const {
    if (ref.robot) {
      Eigen::Isometry3d pose;
      robot->framePose(ref.link, pose);
      return pose;
    }
    if (ref.object->door) return ref.object->door->partPose(ref.door_part);
    return toEigen(ref.object->body->getWorldTransform());
  }

  void applyForce(const BodyRef& ref, const Eigen::Vector3d& force, const Eigen::Vector3d& point) {
    if (ref.robot)
      robot->applyForce(ref.link, force, point);
    else if (ref.object->door)
      ref.object->door->applyForce(ref.door_part, force, point);
    else
      ref.object->body->applyForce(toBt(force), toBt(point - toEigen(ref.object->body->getCenterOfMassPosition())));
  }

  void applyWrenches() {
    for (auto it = wrenches.begin(); it != wrenches.end();) {
      const Eigen::Isometry3d pose = comPose(it->target);
      const Eigen::Vector3d point = it->at_com ? pose.translation() : Eigen::Vector3d(pose * it->local_point);
      if (!it->at_com || it->target.robot || it->target.object->door)
        applyForce(it->target, it->force, point);
      else
        it->target.object->body->applyCentralForce(toBt(it->force));
      if (it->torque.squaredNorm() > 0) applyTorque(it->target, it->torque);
      it = --it->steps_left <= 0 ? wrenches.erase(it) : std::next(it);
    }
  }

  void applyTorque(const BodyRef& ref, const Eigen::Vector3d& torque) {
    if (ref.robot)
      robot->applyTorque(ref.link, torque);
    else if (ref.object->door)
      ref.object->door->applyTorque(ref.door_part, torque);
    else
      ref.object->body->applyTorque(toBt(torque));
  }

  void applySupport() {
    support_force.setZero();
    support_torque.setZero();
    if (!support.enabled || !robot) return;
    const Eigen::Isometry3d pose = robot->basePose();
    const Eigen::AngleAxisd error(support_reference.linear() * pose.linear().transpose());
    support_force = support.linear_stiffness * (support_reference.translation() - pose.translation()) -
                    support.linear_damping * robot->baseLinearVelocity();
    support_torque = support.angular_stiffness * error.angle() * error.axis() -
                     support.angular_damping * robot->baseAngularVelocity();
    robot->applyForce(robot_config.base_link, support_force, pose.translation());
    // RobotModel::applyForce adds the moment of the force about the COM; the torque is extra.
    robot->addBaseWrench(Eigen::Vector3d::Zero(), support_torque);
  }

  void step() {
    if (robot) {
      robot->jointState(q, qd);
      servos->torques(q, qd, tau);
      const auto& joints = robot->joints();
      for (size_t i = 0; i < tau.size(); ++i) tau[i] -= joints[i].damping * qd[i];
      robot->addJointTorques(tau);
      applySupport();
    }
    for (auto& object : objects)
      if (object.door) object.door->update();
    applyWrenches();
    // Grasps change at 200 Hz: contacts and hand commands do not need the physics rate.
    if (grasps && steps % 5 == 0)
      grasps->update(*servos,
                     [this](const btCollisionObject* other, GraspBody& body) { return graspable(other, body); });
    world->stepSimulation(dt, 0, dt);
    time += dt;
    ++steps;
  }
};

PhysicsWorld::PhysicsWorld(const WorldDescription& world, const RobotConfig& robot, double dt)
    : impl_(std::make_unique<Impl>(world, robot, dt)) {}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::step() { impl_->step(); }
double PhysicsWorld::time() const { return impl_->time; }
double PhysicsWorld::dt() const { return impl_->dt; }
const WorldDescription& PhysicsWorld::description() const { return impl_->description; }
bool PhysicsWorld::hasRobot() const { return impl_->robot != nullptr; }

const std::vector<std::string>& PhysicsWorld::jointNames() const {
  static const std::vector<std::string> none;
  return impl_->servos ? impl_->servos->names() : none;
}

void PhysicsWorld::jointState(std::vector<double>& q, std::vector<double>& qd) const {
  if (impl_->robot) impl_->robot->jointState(q, qd);
}

const std::vector<double>& PhysicsWorld::appliedTorques() const { return impl_->tau; }

JointServoBank& PhysicsWorld::servos() {
  if (!impl_->servos) throw std::logic_error("this world has no robot");
  return *impl_->servos;
}

Eigen::Isometry3d PhysicsWorld::basePose() const {
  return impl_->robot ? impl_->robot->basePose() : Eigen::Isometry3d::Identity();
}
Eigen::Vector3d PhysicsWorld::baseLinearVelocity() const {
  return impl_->robot ? impl_->robot->baseLinearVelocity() : Eigen::Vector3d::Zero();
}
Eigen::Vector3d PhysicsWorld::baseAngularVelocity() const {
  return impl_->robot ? impl_->robot->baseAngularVelocity() : Eigen::Vector3d::Zero();
}

bool PhysicsWorld::framePose(const std::string& frame, Eigen::Isometry3d& pose) const {
  return impl_->robot && impl_->robot->framePose(frame, pose);
}

void PhysicsWorld::setPelvisSupport(const PelvisSupport& support) { impl_->support = support; }

std::pair<Eigen::Vector3d, Eigen::Vector3d> PhysicsWorld::pelvisSupportWrench() const {
  return {impl_->support_force, impl_->support_torque};
}

bool PhysicsWorld::objectState(const std::string& name, ObjectState& state) const {
  for (const auto& s : objectStates())
    if (s.name == name) {
      state = s;
      return true;
    }
  return false;
}

std::vector<ObjectState> PhysicsWorld::objectStates() const {
  std::vector<ObjectState> states;
  if (impl_->robot) {
    ObjectState robot;
    robot.name = "robot";
    robot.type = "robot";
    robot.pose = basePose();
    robot.linear_velocity = baseLinearVelocity();
    robot.angular_velocity = baseAngularVelocity();
    states.push_back(robot);
  }
  for (const auto& object : impl_->objects) {
    ObjectState s;
    s.name = object.description.name;
    s.type = object.description.type;
    s.parameters = object.description.numbers;
    if (object.door) {
      s.pose = object.door->pose();
      s.joints = {{"hinge", object.door->hingeAngle()}, {"lever", object.door->leverAngle()}};
      s.latched = object.door->latched();
    } else {
      s.pose = toEigen(object.body->getWorldTransform()) * Eigen::Translation3d(-object.com);
      s.linear_velocity = toEigen(object.body->getLinearVelocity());
      s.angular_velocity = toEigen(object.body->getAngularVelocity());
    }
    if (impl_->grasps) s.held_by = impl_->grasps->holder(s.name);
    states.push_back(s);
  }
  return states;
}

bool PhysicsWorld::applyWrench(const std::string& body, const Eigen::Vector3d& force, const Eigen::Vector3d& torque,
                               const Eigen::Vector3d& point, bool at_com, double duration, std::string* error) {
  BodyRef ref;
  if (!impl_->resolve(body, ref, error)) return false;
  const int steps = std::max(1, static_cast<int>(std::lround(duration / impl_->dt)));
  impl_->wrenches.push_back({ref, force, torque, impl_->comPose(ref).inverse() * point, at_com, steps});
  return true;
}

bool PhysicsWorld::applyImpulse(const std::string& body, const Eigen::Vector3d& impulse, const Eigen::Vector3d& point,
                                bool at_com, std::string* error) {
  BodyRef ref;
  if (!impl_->resolve(body, ref, error)) return false;
  if (!ref.robot && !ref.object->door) {
    auto* rigid = ref.object->body.get();
    const btVector3 rel = at_com ? btVector3(0, 0, 0) : toBt(point) - rigid->getCenterOfMassPosition();
    rigid->applyImpulse(toBt(impulse), rel);
    return true;
  }
  // Articulated bodies take impulses as a force held for one step: the same momentum change.
  return applyWrench(body, impulse / impl_->dt, Eigen::Vector3d::Zero(), point, at_com, impl_->dt, error);
}

bool PhysicsWorld::setObjectPose(const std::string& name, const Eigen::Isometry3d& pose, std::string* error) {
  if (name == "robot" && impl_->robot) {
    impl_->robot->setState(pose, impl_->robot_config.home_pose);
    impl_->support_reference = pose;
    return true;
  }
  SimObject* object = impl_->find(name);
  if (!object) {
    if (error) *error = "no object '" + name + "'";
    return false;
  }
  if (impl_->grasps) impl_->grasps->release(name);  // a teleported object leaves the hand
  if (object->door) {
    if (error) *error = "doors are fixed in their walls; remove and add one to move it";
    return false;
  }
  const btTransform transform = toBt(pose * Eigen::Translation3d(object->com));
  object->body->setWorldTransform(transform);
  object->motion->setWorldTransform(transform);
  object->body->setLinearVelocity(btVector3(0, 0, 0));
  object->body->setAngularVelocity(btVector3(0, 0, 0));
  object->body->clearForces();
  impl_->world->updateSingleAabb(object->body.get());
  return true;
}

bool PhysicsWorld::addObject(const ObjectDescription& object, std::string* error) {
  return impl_->addObject(object, error);
}

bool PhysicsWorld::removeObject(const std::string& name, std::string* error) {
  for (auto it = impl_->objects.begin(); it != impl_->objects.end(); ++it)
    if (it->description.name == name) {
      impl_->destroy(*it);
      impl_->objects.erase(it);
      return true;
    }
  if (error) *error = "no object '" + name + "'";
  return false;
}

bool PhysicsWorld::setDoorAngles(const std::string& name, double hinge, double lever, std::string* error) {
  SimObject* object = impl_->find(name);
  if (!object || !object->door) {
    if (error) *error = "no door '" + name + "'";
    return false;
  }
  object->door->setAngles(hinge, lever);
  return true;
}

std::vector<BodyContact> PhysicsWorld::contacts() const {
  const Impl& w = *impl_;
  auto name_of = [&w](const btCollisionObject* object) -> std::string {
    if (object == w.floor.get()) return "floor";
    if (const auto* link = btMultiBodyLinkCollider::upcast(object)) {
      if (w.robot && link->m_multiBody == w.robot->multiBody()) return "robot/" + w.robot->linkName(link->m_link);
      for (const auto& o : w.objects)
        if (o.door && o.door->multiBody() == link->m_multiBody)
          return o.description.name + (link->m_link < 0 ? "/frame" : link->m_link == 0 ? "/panel" : "/lever");
    }
    for (const auto& o : w.objects)
      if (o.body.get() == object) return o.description.name;
    return "unnamed";
  };
  return collectContacts(w.dispatcher, w.dt, name_of);
}

void PhysicsWorld::collectRenderItems(std::vector<RenderItem>& out) const {
  // The floor: a large thin box, so the camera sees it like any other surface.
  RenderItem floor;
  floor.shape = Shape::box(60.0, 60.0, 0.02);
  floor.world.translation() = Eigen::Vector3d(0, 0, -0.01);
  floor.color = {0.45f, 0.45f, 0.47f};
  out.push_back(floor);
  if (impl_->robot) {
    const size_t first = out.size();
    impl_->robot->collectRenderItems(out);
    for (size_t i = first; i < out.size(); ++i) out[i].instance = impl_->robot_instance;
  }
  for (const auto& object : impl_->objects) {
    if (object.door) {
      object.door->collectRenderItems(out);
      continue;
    }
    const Eigen::Isometry3d pose = toEigen(object.body->getWorldTransform());
    for (const auto& part : object.parts) out.push_back({part.shape, pose * part.local, part.color, part.instance});
  }
}

const std::vector<InstanceInfo>& PhysicsWorld::instances() const { return impl_->instances; }
}  // namespace bullet_sim
