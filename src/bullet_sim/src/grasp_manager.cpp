#include "grasp_manager.h"

#include "bullet_helpers.h"
#include "bullet_sim/robot_model.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <stdexcept>

namespace bullet_sim {
namespace {
btMatrix3x3 toBtMatrix(const Eigen::Matrix3d& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}

Eigen::Isometry3d multibodyComPose(const btMultiBody* body, int link) {
  if (link < 0) return toEigen(body->getBaseWorldTransform());
  return poseFrom(body->localFrameToWorld(link, btMatrix3x3::getIdentity()),
                  body->localPosToWorld(link, btVector3(0, 0, 0)));
}
}  // namespace

GraspManager::GraspManager(btMultiBodyDynamicsWorld* world, RobotModel* robot, const GraspConfig& config, double dt)
    : world_(world), robot_(robot), config_(config), dt_(dt) {
  for (const auto& hand_config : config.hands) {
    Hand hand;
    hand.config = hand_config;
    for (const auto& link : hand_config.links) {
      int index;
      if (!robot->linkIndex(link, index))
        throw std::runtime_error("grasp: hand '" + hand_config.name + "' names unknown link '" + link + "'");
      if (hand.links.empty()) hand.palm_link = index;
      hand.links.insert(index);
    }
    if (hand.links.empty()) throw std::runtime_error("grasp: hand '" + hand_config.name + "' lists no links");
    for (const auto& joint : hand_config.closing_joints) {
      const int index = robot->jointIndex(joint);
      if (index < 0)
        throw std::runtime_error("grasp: hand '" + hand_config.name + "' names unknown joint '" + joint + "'");
      hand.closing_joints.push_back(index);
    }
    hands_.push_back(std::move(hand));
  }
}

GraspManager::~GraspManager() {
  for (auto& hand : hands_) letGo(hand);
}

double GraspManager::commandedClosure(const Hand& hand, const JointServoBank& servos) const {
  if (hand.closing_joints.empty()) return 0.0;
  double sum = 0.0;
  for (int joint : hand.closing_joints) sum += servos.target(joint).position;
  return sum / hand.closing_joints.size();
}

void GraspManager::update(const JointServoBank& servos, const Resolver& resolve) {
  for (auto& hand : hands_) {
    const double closure = commandedClosure(hand, servos);
    if (hand.constraint) {
      // Opening the hand lets go; so does an object pulled out harder than the grip holds.
      if (closure < config_.open_threshold || pivotGap(hand) > config_.slip_distance) letGo(hand);
      continue;
    }
    if (closure > config_.close_threshold) startGrasp(hand, resolve);
  }
}

bool GraspManager::startGrasp(Hand& hand, const Resolver& resolve) {
  btDispatcher* dispatcher = world_->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    for (int side = 0; side < 2; ++side) {
      const btCollisionObject* mine = side == 0 ? manifold->getBody0() : manifold->getBody1();
      const btCollisionObject* other = side == 0 ? manifold->getBody1() : manifold->getBody0();
      const auto* collider = btMultiBodyLinkCollider::upcast(mine);
      if (!collider || collider->m_multiBody != robot_->multiBody() || !hand.links.count(collider->m_link)) continue;
      GraspBody body;
      if (!resolve(other, body)) continue;
      for (const auto& h : hands_)
        if (h.constraint && h.held.name == body.name)
          return false;  // one hand per object: the other hand already holds it
      bool touching = false;
      Eigen::Vector3d contact = Eigen::Vector3d::Zero();
      for (int c = 0; c < manifold->getNumContacts(); ++c)
        if (manifold->getContactPoint(c).getDistance() < 0.003) {
          const btManifoldPoint& p = manifold->getContactPoint(c);
          contact = toEigen(side == 0 ? p.getPositionWorldOnA() : p.getPositionWorldOnB());
          touching = true;
          break;
        }
      if (!touching) continue;
      // Fix the current pose relative to the palm (a finger keeps moving as it closes), with both
      // constraint frames the world axes at the contact point.
      const int link = hand.palm_link;
      const Eigen::Isometry3d a = robot_->linkComPose(link);
      const Eigen::Isometry3d b = heldComPose(body);
      const btVector3 pivot_a = toBt(a.inverse() * contact), pivot_b = toBt(b.inverse() * contact);
      // Bullet maps a multibody link's frame to the world as R_link * frame but a rigid body's as
      // frame^T * R_body, so "the world axes" are R^T for a link and R for a rigid body.
      const btMatrix3x3 frame_a = toBtMatrix(a.linear().transpose());
      const btMatrix3x3 frame_b =
          toBtMatrix(body.rigid ? Eigen::Matrix3d(b.linear()) : Eigen::Matrix3d(b.linear().transpose()));
      if (body.rigid)
        hand.constraint =
            new btMultiBodyFixedConstraint(robot_->multiBody(), link, body.rigid, pivot_a, pivot_b, frame_a, frame_b);
      else
        hand.constraint = new btMultiBodyFixedConstraint(robot_->multiBody(), link, body.multibody, body.link, pivot_a,
                                                         pivot_b, frame_a, frame_b);
      hand.constraint->setMaxAppliedImpulse(config_.max_force * dt_);
      world_->addMultiBodyConstraint(hand.constraint);
      hand.held = body;
      hand.hand_link = link;
      return true;
    }
  }
  return false;
}

Eigen::Isometry3d GraspManager::heldComPose(const GraspBody& body) const {
  if (body.rigid) return toEigen(body.rigid->getWorldTransform());
  return multibodyComPose(body.multibody, body.link);
}

double GraspManager::pivotGap(const Hand& hand) const {
  const Eigen::Vector3d a = robot_->linkComPose(hand.hand_link) * toEigen(hand.constraint->getPivotInA());
  const Eigen::Vector3d b = heldComPose(hand.held) * toEigen(hand.constraint->getPivotInB());
  return (a - b).norm();
}

void GraspManager::letGo(Hand& hand) {
  if (!hand.constraint) return;
  world_->removeMultiBodyConstraint(hand.constraint);
  delete hand.constraint;
  hand.constraint = nullptr;
  hand.held = GraspBody();
}

void GraspManager::release(const std::string& object) {
  for (auto& hand : hands_)
    if (hand.constraint && (hand.held.name == object || hand.held.name.rfind(object + "/", 0) == 0)) letGo(hand);
}

std::string GraspManager::holder(const std::string& object) const {
  for (const auto& hand : hands_)
    if (hand.constraint && (hand.held.name == object || hand.held.name.rfind(object + "/", 0) == 0))
      return hand.config.name;
  return "";
}
}  // namespace bullet_sim
