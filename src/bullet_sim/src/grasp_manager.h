// Private to the library: holds objects in the robot's hands with force-bounded fixed
// constraints (see GraspConfig in robot_config.h for when a grasp starts and ends).
#pragma once

#include "bullet_sim/joint_servo.h"
#include "bullet_sim/robot_config.h"

#include <Eigen/Geometry>
#include <functional>
#include <set>
#include <string>
#include <vector>

class btCollisionObject;
class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyFixedConstraint;
class btRigidBody;

namespace bullet_sim {
class RobotModel;

// Something a hand may hold: a rigid body, or a link of another multibody (a door lever).
struct GraspBody {
  std::string name;
  btRigidBody* rigid = nullptr;
  btMultiBody* multibody = nullptr;
  int link = -1;
};

class GraspManager {
 public:
  // Says whether a collision object may be held, and what it is.
  using Resolver = std::function<bool(const btCollisionObject*, GraspBody&)>;

  GraspManager(btMultiBodyDynamicsWorld* world, RobotModel* robot, const GraspConfig& config, double dt);
  ~GraspManager();
  GraspManager(const GraspManager&) = delete;
  GraspManager& operator=(const GraspManager&) = delete;

  // Starts and ends grasps from the hands' commands and the current contacts.
  void update(const JointServoBank& servos, const Resolver& resolve);
  // Lets go of an object that is about to be removed or moved by force.
  void release(const std::string& object);
  // The hand holding `object` ("" if none); object names as the resolver gave them.
  std::string holder(const std::string& object) const;

 private:
  struct Hand {
    HandConfig config;
    std::set<int> links;
    std::vector<int> closing_joints;  // indices into the servo bank
    btMultiBodyFixedConstraint* constraint = nullptr;
    GraspBody held;
    int hand_link = -1;
    int palm_link = -1;  // the first listed link: what a held object is fixed to
  };
  double commandedClosure(const Hand& hand, const JointServoBank& servos) const;
  bool startGrasp(Hand& hand, const Resolver& resolve);
  void letGo(Hand& hand);
  Eigen::Isometry3d heldComPose(const GraspBody& body) const;
  double pivotGap(const Hand& hand) const;

  btMultiBodyDynamicsWorld* world_;
  RobotModel* robot_;
  GraspConfig config_;
  double dt_;
  std::vector<Hand> hands_;
};
}  // namespace bullet_sim
