#include "bullet_sim/door.h"

#include "bullet_helpers.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>
#include <stdexcept>

namespace bullet_sim {
namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kLatchPlay = 0.003;  // rad the latched panel rattles in its strike
constexpr double kGap = 0.004;        // m between panel and posts
const Color kPanelColor{0.55f, 0.36f, 0.2f};
const Color kFrameColor{0.35f, 0.35f, 0.38f};
const Color kWallColor{0.86f, 0.84f, 0.78f};
const Color kLeverColor{0.78f, 0.78f, 0.8f};

Eigen::Isometry3d at(double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); }
Eigen::Isometry3d alongX(double x, double y, double z) {
  return at(x, y, z) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
}
}  // namespace

DoorParameters DoorParameters::fromDescription(const ObjectDescription& o) {
  DoorParameters p;
  p.width = o.number("width", p.width);
  p.height = o.number("height", p.height);
  p.thickness = o.number("thickness", p.thickness);
  p.frame_depth = o.number("frame_depth", p.frame_depth);
  p.post_width = o.number("post_width", p.post_width);
  p.wall_width = o.number("wall_width", p.wall_width);
  p.panel_mass = o.number("panel_mass", p.panel_mass);
  p.hinge_right = o.text("hinge_side", "right") == "right";
  p.push = o.text("opens", "pull") == "push";
  p.max_open = o.number("max_open_deg", p.max_open / kDeg) * kDeg;
  p.closer_stiffness = o.number("closer.stiffness", p.closer_stiffness);
  p.closer_preload = o.number("closer.preload", p.closer_preload);
  p.closer_damping = o.number("closer.damping", p.closer_damping);
  p.hinge_friction = o.number("hinge_friction", p.hinge_friction);
  p.lever_height = o.number("lever.height", p.lever_height);
  p.lever_length = o.number("lever.length", p.lever_length);
  p.lever_stiffness = o.number("lever.stiffness", p.lever_stiffness);
  p.lever_preload = o.number("lever.preload", p.lever_preload);
  p.lever_damping = o.number("lever.damping", p.lever_damping);
  p.lever_max = o.number("lever.max_deg", p.lever_max / kDeg) * kDeg;
  p.lever_release = o.number("lever.release_deg", p.lever_release / kDeg) * kDeg;
  const std::string handle = o.text("handle", "lever");
  if (handle == "knob")
    p.handle = DoorHandle::Knob;
  else if (handle == "push_bar")
    p.handle = DoorHandle::PushBar;
  else if (handle != "lever")
    throw std::runtime_error("door " + o.name + ": handle must be lever, knob or push_bar, not '" + handle + "'");
  if (p.handle == DoorHandle::PushBar && !p.push)
    throw std::runtime_error("door " + o.name + ": a push bar needs opens: push");
  return p;
}

const char* DoorParameters::handleClass() const {
  switch (handle) {
    case DoorHandle::Knob: return "door_knob";
    case DoorHandle::PushBar: return "push_bar";
    default: return "door_lever";
  }
}

Door::Door(btMultiBodyDynamicsWorld* world, const DoorParameters& p, const Eigen::Isometry3d& pose, double dt,
           int panel_instance, int lever_instance, int frame_instance)
    : world_(world), params_(p), pose_(pose) {
  const double side = p.hinge_right ? 1.0 : -1.0;  // +1: panel extends from the hinge toward +y
  const double hinge_axis_sign = (p.hinge_right != p.push) ? 1.0 : -1.0;
  const double lever_axis_sign = side;
  const double half_depth = p.frame_depth / 2;
  // Pull: panel flush with the near face, hinge at the near face. Push: both at the far face.
  const double face = p.push ? half_depth : -half_depth;
  const double panel_x = p.push ? half_depth - p.thickness / 2 : -half_depth + p.thickness / 2;
  const Eigen::Vector3d hinge(face, -side * p.width / 2, 0.0);
  const double panel_width = p.width - 2 * kGap;
  const double panel_height = p.height - 0.015;
  panel_com_ = Eigen::Vector3d(panel_x - face, side * p.width / 2, 0.01 + panel_height / 2);
  // Lever and knob: spindle on the latch side, lever pointing back toward the hinge. Push bar: a
  // horizontal pivot line on the approach face, above the bar.
  const bool bar = p.handle == DoorHandle::PushBar;
  const Eigen::Vector3d lever_pivot_in_panel =
      bar ? Eigen::Vector3d(panel_x - face - p.thickness / 2, side * p.width / 2, p.lever_height + 0.04)
          : Eigen::Vector3d(panel_x - face, side * (p.width - 0.075), p.lever_height);
  // Pressing a bar toward the panel (+x) is a positive turn about -y.
  const btVector3 handle_axis = bar ? btVector3(0, -1, 0) : btVector3(lever_axis_sign, 0, 0);
  // The handle is balanced about its spindle (real levers carry a counterweight or a preloaded
  // spring for this), so gravity does not turn it and the spring parameters mean what they say.
  lever_com_ = Eigen::Vector3d::Zero();
  const double lever_mass = 0.3;

  body_ = new btMultiBody(2, 0.0, btVector3(0, 0, 0), true, false);
  body_->setBaseWorldTransform(toBt(pose));
  const Shape panel_shape = Shape::box(p.thickness, panel_width, panel_height);
  body_->setupRevolute(0, p.panel_mass, toBt(primitiveInertia(panel_shape, p.panel_mass)), -1,
                       btQuaternion::getIdentity(), btVector3(0, 0, hinge_axis_sign), toBt(hinge), toBt(panel_com_),
                       true);
  const Eigen::Vector3d lever_inertia(2e-4, 1e-4, 6e-4);  // a 0.3 kg bar pair about its pivot
  body_->setupRevolute(1, lever_mass, toBt(lever_inertia), 0, btQuaternion::getIdentity(), handle_axis,
                       toBt(lever_pivot_in_panel - panel_com_), toBt(lever_com_), true);
  body_->setHasSelfCollision(false);
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->finalizeMultiDof();
  world_->addMultiBody(body_);

  // Frame: posts, header, door stop strips behind the panel, and the wall around it.
  const double post_height = p.height + 0.1;
  for (double s : {-1.0, 1.0}) {
    const double y = s * (p.width / 2 + p.post_width / 2);
    addPart(-1, Shape::box(p.frame_depth, p.post_width, post_height), at(0, y, post_height / 2), kFrameColor,
            frame_instance, true);
    if (p.wall_width > 0) {
      const double wy = s * (p.width / 2 + p.post_width + p.wall_width / 2);
      addPart(-1, Shape::box(p.frame_depth - 0.02, p.wall_width, p.height + 0.5), at(0, wy, (p.height + 0.5) / 2),
              kWallColor, 0, true);
    }
  }
  addPart(-1, Shape::box(p.frame_depth, p.width + 2 * p.post_width, 0.1), at(0, 0, p.height + 0.05), kFrameColor,
          frame_instance, true);
  if (p.wall_width > 0)
    addPart(-1, Shape::box(p.frame_depth - 0.02, p.width + 2 * p.post_width, 0.4), at(0, 0, p.height + 0.3), kWallColor,
            0, true);
  const double stop_x = p.push ? panel_x - p.thickness / 2 - 0.0075 : panel_x + p.thickness / 2 + 0.0075;
  for (double s : {-1.0, 1.0})
    addPart(-1, Shape::box(0.015, 0.015, p.height), at(stop_x, s * (p.width / 2 - 0.0075), p.height / 2), kFrameColor,
            frame_instance, false);
  addPart(-1, Shape::box(0.015, p.width, 0.015), at(stop_x, 0, p.height - 0.0075), kFrameColor, frame_instance, false);

  // Panel (link 0, frame at the hinge) with the lever roses on both faces.
  addPart(0, panel_shape, at(panel_com_.x(), panel_com_.y(), panel_com_.z()), kPanelColor, panel_instance, true);
  if (!bar)
    for (double s : {-1.0, 1.0})
      addPart(0, Shape::cylinder(0.03, 0.012),
              alongX(lever_pivot_in_panel.x() + s * (p.thickness / 2 + 0.006), lever_pivot_in_panel.y(),
                     lever_pivot_in_panel.z()),
              kLeverColor, lever_instance, false);

  // Handle (link 1, frame at its pivot).
  if (bar) {
    const double length = 0.7 * p.width;
    addPart(1, Shape::box(0.03, length, 0.04), at(-0.06, 0, -0.04), kLeverColor, lever_instance, true);
    for (double s : {-1.0, 1.0})
      addPart(1, Shape::box(0.05, 0.02, 0.02), at(-0.025, s * (length / 2 - 0.02), -0.02), kLeverColor, lever_instance,
              false);
  } else
    for (double s : {-1.0, 1.0}) {
      addPart(1, Shape::cylinder(0.011, 0.055), alongX(s * (p.thickness / 2 + 0.03), 0, 0), kLeverColor, lever_instance,
              true);
      if (p.handle == DoorHandle::Lever)
        addPart(1, Shape::box(0.022, p.lever_length, 0.022),
                at(s * (p.thickness / 2 + 0.055), -side * (p.lever_length / 2 - 0.011), 0), kLeverColor, lever_instance,
                true);
      else
        addPart(1, Shape::sphere(0.03), at(s * (p.thickness / 2 + 0.07), 0, 0), kLeverColor, lever_instance, true);
    }

  latch_ = new btMultiBodyJointLimitConstraint(body_, 0, 0.0, kLatchPlay);
  constraints_.push_back(latch_);
  constraints_.push_back(new btMultiBodyJointLimitConstraint(body_, 1, 0.0, p.lever_max));
  // Coulomb hinge friction: a zero-velocity motor whose impulse is bounded by friction * dt.
  constraints_.push_back(new btMultiBodyJointMotor(body_, 0, 0.0, p.hinge_friction * dt));
  for (auto* c : constraints_) world_->addMultiBodyConstraint(c);

  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body_->forwardKinematics(world_to_local, local_origin);
  body_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

void Door::addPart(int link, const Shape& shape, const Eigen::Isometry3d& local_in_link, const Color& color,
                   int instance, bool collide) {
  const Eigen::Vector3d com = link == 0 ? panel_com_ : link == 1 ? lever_com_ : Eigen::Vector3d::Zero();
  const Eigen::Isometry3d local = Eigen::Translation3d(-com) * local_in_link;
  VisualPart part;
  part.shape = shape;
  part.local = local;
  part.color = color;
  part.instance = instance;
  visuals_.emplace_back(link, part);
  if (!collide) return;
  btMultiBodyLinkCollider* collider = link < 0 ? body_->getBaseCollider() : body_->getLink(link).m_collider;
  if (!collider) {
    shapes_.push_back(std::make_unique<btCompoundShape>());
    collider = new btMultiBodyLinkCollider(body_, link);
    collider->setCollisionShape(shapes_.back().get());
    collider->setFriction(0.8);
    if (link < 0) {
      body_->setBaseCollider(collider);
      // The frame never moves: static filter keeps it out of static-static pair tests.
      collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      world_->addCollisionObject(collider, btBroadphaseProxy::StaticFilter,
                                 btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    } else {
      body_->getLink(link).m_collider = collider;
      world_->addCollisionObject(collider, btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    }
    colliders_.push_back(collider);
  }
  auto* compound = static_cast<btCompoundShape*>(collider->getCollisionShape());
  shapes_.push_back(makeCollisionShape(shape));
  compound->addChildShape(toBt(local), shapes_.back().get());
  // The broadphase caches the collider's bounds; refresh them after growing the compound.
  world_->updateSingleAabb(collider);
}

Door::~Door() {
  for (auto* c : constraints_) {
    world_->removeMultiBodyConstraint(c);
    delete c;
  }
  for (auto* collider : colliders_) {
    world_->removeCollisionObject(collider);
    delete collider;
  }
  world_->removeMultiBody(body_);
  delete body_;
}

void Door::update() {
  const double theta = body_->getJointPos(0);
  const double omega = body_->getJointVel(0);
  const double phi = body_->getJointPos(1);
  const double phi_dot = body_->getJointVel(1);
  body_->addJointTorque(0,
                        -(params_.closer_preload + params_.closer_stiffness * theta) - params_.closer_damping * omega);
  body_->addJointTorque(1, -(params_.lever_preload + params_.lever_stiffness * phi) - params_.lever_damping * phi_dot);
  // The bolt stays out while the lever is turned; a closing panel pushes it in over the strike
  // bevel and it snaps into the strike once the panel is nearly shut.
  latched_ = phi < params_.lever_release && theta < params_.latch_engage;
  latch_->setUpperBound(latched_ ? kLatchPlay : params_.max_open);
}

double Door::hingeAngle() const { return body_->getJointPos(0); }
double Door::hingeVelocity() const { return body_->getJointVel(0); }
double Door::leverAngle() const { return body_->getJointPos(1); }

Eigen::Isometry3d Door::comPose(int link) const {
  if (link < 0) return pose_;
  return poseFrom(body_->localFrameToWorld(link, btMatrix3x3::getIdentity()),
                  body_->localPosToWorld(link, btVector3(0, 0, 0)));
}

Eigen::Isometry3d Door::partPose(int part) const {
  const Eigen::Vector3d com = part == 0 ? panel_com_ : lever_com_;
  return comPose(part) * Eigen::Translation3d(-com);
}

void Door::applyForce(int part, const Eigen::Vector3d& force, const Eigen::Vector3d& point) {
  const Eigen::Vector3d torque = (point - comPose(part).translation()).cross(force);
  body_->addLinkForce(part, toBt(force));
  body_->addLinkTorque(part, toBt(torque));
}

void Door::applyTorque(int part, const Eigen::Vector3d& torque) { body_->addLinkTorque(part, toBt(torque)); }

void Door::setAngles(double hinge, double lever) {
  body_->setJointPos(0, hinge);
  body_->setJointVel(0, 0.0);
  body_->setJointPos(1, lever);
  body_->setJointVel(1, 0.0);
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body_->forwardKinematics(world_to_local, local_origin);
  body_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

void Door::collectRenderItems(std::vector<RenderItem>& out) const {
  const Eigen::Isometry3d poses[3] = {pose_, comPose(0), comPose(1)};
  for (const auto& [link, part] : visuals_)
    out.push_back({part.shape, poses[link + 1] * part.local, part.color, part.instance});
}
}  // namespace bullet_sim
