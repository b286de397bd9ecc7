#include "bullet_sim/robot_model.h"

#include "bullet_helpers.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <stdexcept>

namespace bullet_sim {
namespace {
Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  pose.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return pose;
}

bool toShape(const urdf::GeometrySharedPtr& geometry, Shape& shape) {
  if (!geometry) return false;
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& d = std::static_pointer_cast<urdf::Box>(geometry)->dim;
      shape = Shape::box(d.x, d.y, d.z);
      return true;
    }
    case urdf::Geometry::SPHERE:
      shape = Shape::sphere(std::static_pointer_cast<urdf::Sphere>(geometry)->radius);
      return true;
    case urdf::Geometry::CYLINDER: {
      const auto c = std::static_pointer_cast<urdf::Cylinder>(geometry);
      shape = Shape::cylinder(c->radius, c->length);
      return true;
    }
    default: return false;  // meshes: not simulated (the generated humanoid uses primitives only)
  }
}

// Bullet wants a diagonal inertia in the link's (joint) frame. URDF inertias may be rotated;
// the generated humanoid's are diagonal, others are approximated by the rotated diagonal.
Eigen::Vector3d diagonalInertia(const urdf::Inertial& inertial) {
  Eigen::Matrix3d I;
  I << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz, inertial.ixz, inertial.iyz,
      inertial.izz;
  const Eigen::Matrix3d R = toEigen(inertial.origin).linear();
  return (R * I * R.transpose()).diagonal().cwiseMax(1e-6);
}

btQuaternion toBtQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
}  // namespace

RobotModel::RobotModel(const std::string& urdf_xml, const std::string& base_link, btMultiBodyDynamicsWorld* world)
    : world_(world) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw std::runtime_error("robot URDF does not parse");
  const urdf::LinkConstSharedPtr root = model->getLink(base_link);
  if (!root) throw std::runtime_error("robot URDF has no base link '" + base_link + "'");

  // Depth-first list of the joints that become multibody links, so parents come first.
  struct Pending {
    urdf::JointConstSharedPtr joint;
    urdf::LinkConstSharedPtr child;
  };
  std::vector<Pending> bodies;
  std::function<void(const urdf::LinkConstSharedPtr&)> visit = [&](const urdf::LinkConstSharedPtr& link) {
    for (const auto& joint : link->child_joints) {
      const auto child = model->getLink(joint->child_link_name);
      const bool massive = child->inertial && child->inertial->mass > 0.0;
      if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS ||
          (joint->type == urdf::Joint::FIXED && massive))
        bodies.push_back({joint, child});
      else if (joint->type != urdf::Joint::FIXED)
        throw std::runtime_error("joint '" + joint->name + "': only revolute, continuous and fixed are simulated");
      visit(child);
    }
  };
  visit(root);

  auto massOf = [](const urdf::LinkConstSharedPtr& link) { return link->inertial ? link->inertial->mass : 0.0; };
  auto comOf = [](const urdf::LinkConstSharedPtr& link) -> Eigen::Vector3d {
    if (!link->inertial) return Eigen::Vector3d::Zero();
    return toEigen(link->inertial->origin).translation();
  };
  if (massOf(root) <= 0.0) throw std::runtime_error("robot base link must have mass");

  base_com_offset_ = comOf(root);
  body_ = new btMultiBody(static_cast<int>(bodies.size()), massOf(root), toBt(diagonalInertia(*root->inertial)), false,
                          false);
  body_->setHasSelfCollision(false);
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  total_mass_ = massOf(root);

  std::map<std::string, int> link_index{{root->name, -1}};
  std::map<std::string, Eigen::Vector3d> com{{root->name, base_com_offset_}};
  frames_[root->name] = {-1, Eigen::Isometry3d(Eigen::Translation3d(-base_com_offset_))};

  for (size_t i = 0; i < bodies.size(); ++i) {
    const auto& joint = bodies[i].joint;
    const auto& child = bodies[i].child;
    // The parent may be a massless fixed frame: walk up to the nearest simulated link.
    Eigen::Isometry3d parent_to_joint = toEigen(joint->parent_to_joint_origin_transform);
    std::string parent = joint->parent_link_name;
    while (!link_index.count(parent)) {
      const auto up = model->getLink(parent)->parent_joint;
      parent_to_joint = toEigen(up->parent_to_joint_origin_transform) * parent_to_joint;
      parent = up->parent_link_name;
    }
    const int index = static_cast<int>(i);
    const Eigen::Vector3d child_com = comOf(child);
    const btQuaternion parent_to_this = toBtQuaternion(parent_to_joint.linear().transpose());
    const btVector3 pivot_offset = toBt(parent_to_joint.translation() - com[parent]);
    const btVector3 inertia = toBt(diagonalInertia(*child->inertial));
    if (joint->type == urdf::Joint::FIXED)
      body_->setupFixed(index, child->inertial->mass, inertia, link_index[parent], parent_to_this, pivot_offset,
                        toBt(child_com));
    else {
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      body_->setupRevolute(index, child->inertial->mass, inertia, link_index[parent], parent_to_this,
                           toBt(axis.normalized()), pivot_offset, toBt(child_com), true);
      JointInfo info;
      info.name = joint->name;
      info.link = index;
      if (joint->limits) {
        info.lower = joint->limits->lower;
        info.upper = joint->limits->upper;
        info.effort = joint->limits->effort;
        info.velocity = joint->limits->velocity;
      }
      if (joint->type == urdf::Joint::CONTINUOUS) info.lower = info.upper = 0.0;
      if (joint->dynamics) info.damping = joint->dynamics->damping;
      joint_index_[info.name] = static_cast<int>(joints_.size());
      joints_.push_back(info);
    }
    total_mass_ += child->inertial->mass;
    link_index[child->name] = index;
    com[child->name] = child_com;
    frames_[child->name] = {index, Eigen::Isometry3d(Eigen::Translation3d(-child_com))};
  }

  link_index_ = link_index;

  // Massless fixed frames: offsets from the nearest simulated ancestor.
  std::function<void(const urdf::LinkConstSharedPtr&)> addFrames = [&](const urdf::LinkConstSharedPtr& link) {
    for (const auto& joint : link->child_joints) {
      const auto child = model->getLink(joint->child_link_name);
      if (!frames_.count(child->name)) {
        const Frame& parent = frames_.at(link->name);
        frames_[child->name] = {parent.link, parent.offset * toEigen(joint->parent_to_joint_origin_transform)};
      }
      addFrames(child);
    }
  };
  addFrames(root);

  body_->finalizeMultiDof();
  world_->addMultiBody(body_);

  // Collision and visual geometry, relative to each link's COM frame (Bullet's link frame).
  for (const auto& [name, frame] : frames_) {
    const auto link = model->getLink(name);
    if (!link || (frame.link >= 0 && !link_index.count(name)) || (frame.link == -1 && name != root->name)) continue;
    if (!link->collision_array.empty()) {
      auto compound = std::make_unique<btCompoundShape>();
      for (const auto& collision : link->collision_array) {
        Shape shape;
        if (!toShape(collision->geometry, shape)) continue;
        shapes_.push_back(makeCollisionShape(shape));
        compound->addChildShape(toBt(frame.offset * toEigen(collision->origin)), shapes_.back().get());
      }
      auto* collider = new btMultiBodyLinkCollider(body_, frame.link);
      collider->setCollisionShape(compound.get());
      collider->setFriction(1.0);
      collider->setRollingFriction(0.0);
      shapes_.push_back(std::move(compound));
      world_->addCollisionObject(collider, btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
      if (frame.link == -1)
        body_->setBaseCollider(collider);
      else
        body_->getLink(frame.link).m_collider = collider;
      colliders_.push_back(collider);
    }
    for (const auto& visual : link->visual_array) {
      VisualPart part;
      if (!toShape(visual->geometry, part.shape)) continue;
      part.local = frame.offset * toEigen(visual->origin);
      if (visual->material)
        part.color = {visual->material->color.r, visual->material->color.g, visual->material->color.b};
      visuals_.emplace_back(frame.link, part);
    }
  }

  // URDF joint limits are constraints in Bullet; they are not enforced otherwise.
  for (const auto& joint : joints_)
    if (joint.upper > joint.lower) {
      auto* limit = new btMultiBodyJointLimitConstraint(body_, joint.link, joint.lower, joint.upper);
      world_->addMultiBodyConstraint(limit);
      limits_.push_back(limit);
    }
  setState(Eigen::Isometry3d::Identity(), {});
}

RobotModel::~RobotModel() {
  for (auto* limit : limits_) {
    world_->removeMultiBodyConstraint(limit);
    delete limit;
  }
  for (auto* collider : colliders_) {
    world_->removeCollisionObject(collider);
    delete collider;
  }
  world_->removeMultiBody(body_);
  delete body_;
}

bool RobotModel::linkIndex(const std::string& link, int& index) const {
  auto it = link_index_.find(link);
  if (it == link_index_.end()) return false;
  index = it->second;
  return true;
}

std::string RobotModel::linkName(int index) const {
  for (const auto& [name, link] : link_index_)
    if (link == index) return name;
  return "";
}

int RobotModel::jointIndex(const std::string& name) const {
  auto it = joint_index_.find(name);
  return it == joint_index_.end() ? -1 : it->second;
}

void RobotModel::setState(const Eigen::Isometry3d& base_pose, const std::map<std::string, double>& joint_positions) {
  body_->setBaseWorldTransform(toBt(base_pose * Eigen::Translation3d(base_com_offset_)));
  body_->setBaseVel(btVector3(0, 0, 0));
  body_->setBaseOmega(btVector3(0, 0, 0));
  for (const auto& joint : joints_) {
    auto it = joint_positions.find(joint.name);
    body_->setJointPos(joint.link, it == joint_positions.end() ? 0.0 : it->second);
    body_->setJointVel(joint.link, 0.0);
  }
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body_->forwardKinematics(world_to_local, local_origin);
  body_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

void RobotModel::jointState(std::vector<double>& q, std::vector<double>& qd) const {
  q.resize(joints_.size());
  qd.resize(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) {
    q[i] = body_->getJointPos(joints_[i].link);
    qd[i] = body_->getJointVel(joints_[i].link);
  }
}

void RobotModel::addJointTorques(const std::vector<double>& tau) {
  for (size_t i = 0; i < joints_.size() && i < tau.size(); ++i) body_->addJointTorque(joints_[i].link, tau[i]);
}

Eigen::Isometry3d RobotModel::linkComPose(int link) const {
  if (link < 0) return toEigen(body_->getBaseWorldTransform());
  return poseFrom(body_->localFrameToWorld(link, btMatrix3x3::getIdentity()),
                  body_->localPosToWorld(link, btVector3(0, 0, 0)));
}

Eigen::Isometry3d RobotModel::basePose() const { return linkComPose(-1) * Eigen::Translation3d(-base_com_offset_); }

Eigen::Vector3d RobotModel::baseLinearVelocity() const {
  // The COM moves with the base; the base origin differs by omega x offset.
  const Eigen::Vector3d offset = basePose().linear() * base_com_offset_;
  return toEigen(body_->getBaseVel()) - baseAngularVelocity().cross(offset);
}

Eigen::Vector3d RobotModel::baseAngularVelocity() const { return toEigen(body_->getBaseOmega()); }

void RobotModel::addBaseWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  body_->addBaseForce(toBt(force));
  body_->addBaseTorque(toBt(torque));
}

bool RobotModel::framePose(const std::string& frame, Eigen::Isometry3d& pose) const {
  auto it = frames_.find(frame);
  if (it == frames_.end()) return false;
  pose = linkComPose(it->second.link) * it->second.offset;
  return true;
}

bool RobotModel::applyForce(const std::string& link, const Eigen::Vector3d& force, const Eigen::Vector3d& point) {
  auto it = frames_.find(link);
  if (it == frames_.end()) return false;
  const Eigen::Isometry3d com = linkComPose(it->second.link);
  const Eigen::Vector3d torque = (point - com.translation()).cross(force);
  if (it->second.link < 0)
    addBaseWrench(force, torque);
  else {
    body_->addLinkForce(it->second.link, toBt(force));
    body_->addLinkTorque(it->second.link, toBt(torque));
  }
  return true;
}

bool RobotModel::applyTorque(const std::string& link, const Eigen::Vector3d& torque) {
  auto it = frames_.find(link);
  if (it == frames_.end()) return false;
  if (it->second.link < 0)
    addBaseWrench(Eigen::Vector3d::Zero(), torque);
  else
    body_->addLinkTorque(it->second.link, toBt(torque));
  return true;
}

void RobotModel::collectRenderItems(std::vector<RenderItem>& out) const {
  std::map<int, Eigen::Isometry3d> poses;
  for (const auto& [link, part] : visuals_) {
    auto it = poses.find(link);
    if (it == poses.end()) it = poses.emplace(link, linkComPose(link)).first;
    out.push_back({part.shape, it->second * part.local, part.color, part.instance});
  }
}
}  // namespace bullet_sim
