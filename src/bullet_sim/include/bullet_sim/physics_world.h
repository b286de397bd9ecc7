// The simulated world: Bullet multibody dynamics with the humanoid, articulated doors and rigid
// objects, stepped at a fixed rate. Everything a node or a test needs goes through this class;
// Bullet stays behind it (pimpl), so users compile only Eigen and the standard library.
#pragma once

#include "bullet_sim/joint_servo.h"
#include "bullet_sim/robot_config.h"
#include "bullet_sim/shapes.h"
#include "bullet_sim/world_description.h"

#include <Eigen/Geometry>
#include <memory>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace bullet_sim {
// A spring-damper between the pelvis and its start pose, for controller bring-up only.
struct PelvisSupport {
  bool enabled = false;
  double linear_stiffness = 10000.0;  // N/m
  double linear_damping = 1000.0;     // N s/m
  double angular_stiffness = 800.0;   // N m/rad
  double angular_damping = 80.0;      // N m s/rad
};

struct ObjectState {
  std::string name, type;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  std::vector<std::pair<std::string, double>> joints;  // doors: hinge, lever
  bool latched = false;
  std::string held_by;  // the hand holding it (or, for a door, its lever), "" if none
  // The description's numbers as the seed drew them (width, closer.stiffness, ...): for scoring.
  std::map<std::string, double> parameters;
};

// Two bodies touching after the last step, summed over the pair's contact points. Names as for
// applyWrench, plus "<door>/frame" (posts, header, stops, wall) and "floor".
struct BodyContact {
  std::string body_a, body_b;                       // body_a < body_b
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world; weighted by each point's force
  double normal_force = 0.0;                        // N, summed over the points
  int points = 0;
};

class PhysicsWorld {
 public:
  PhysicsWorld(const WorldDescription& world, const RobotConfig& robot, double dt = 0.001);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  void step();
  double time() const;
  double dt() const;
  const WorldDescription& description() const;

  // Robot (all empty / identity without one).
  bool hasRobot() const;
  const std::vector<std::string>& jointNames() const;
  void jointState(std::vector<double>& q, std::vector<double>& qd) const;
  const std::vector<double>& appliedTorques() const;  // servo + joint damping, last step
  JointServoBank& servos();
  Eigen::Isometry3d basePose() const;
  Eigen::Vector3d baseLinearVelocity() const;
  Eigen::Vector3d baseAngularVelocity() const;
  bool framePose(const std::string& frame, Eigen::Isometry3d& pose) const;
  void setPelvisSupport(const PelvisSupport& support);
  // Wrench the support applied in the last step, world frame, torque about the pelvis origin.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> pelvisSupportWrench() const;

  // Objects. Body names: "<object>", "<door>/panel", "<door>/lever", "robot", "robot/<link>".
  std::vector<ObjectState> objectStates() const;
  bool objectState(const std::string& name, ObjectState& state) const;
  bool applyWrench(const std::string& body, const Eigen::Vector3d& force, const Eigen::Vector3d& torque,
                   const Eigen::Vector3d& point, bool at_center_of_mass, double duration, std::string* error);
  bool applyImpulse(const std::string& body, const Eigen::Vector3d& impulse, const Eigen::Vector3d& point,
                    bool at_center_of_mass, std::string* error);
  bool setObjectPose(const std::string& name, const Eigen::Isometry3d& pose, std::string* error);
  bool addObject(const ObjectDescription& object, std::string* error);
  bool removeObject(const std::string& name, std::string* error);
  // Doors only: put the panel and lever at these angles (rad), at rest.
  bool setDoorAngles(const std::string& name, double hinge, double lever, std::string* error);
  // What touches what, one entry per pair (diagnostics and scoring: what stops a door, say).
  std::vector<BodyContact> contacts() const;

  // For the camera and detector.
  void collectRenderItems(std::vector<RenderItem>& out) const;
  const std::vector<InstanceInfo>& instances() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
}  // namespace bullet_sim
