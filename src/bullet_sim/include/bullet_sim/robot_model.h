// The humanoid as a Bullet btMultiBody with a floating base, built from a URDF with urdfdom.
// Revolute joints become multibody links; fixed joints to massive links become fixed links;
// massless fixed frames (camera, sole, palm frames) are kept as offsets for lookups only.
#pragma once

#include "bullet_sim/shapes.h"

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;
class btMultiBodyConstraint;
class btCollisionShape;

namespace bullet_sim {
struct JointInfo {
  std::string name;
  int link = -1;  // multibody link index moved by this joint
  double lower = 0.0, upper = 0.0, effort = 0.0, velocity = 0.0, damping = 0.0;
};

class RobotModel {
 public:
  // Throws std::runtime_error if the URDF does not parse or uses unsupported joints.
  RobotModel(const std::string& urdf_xml, const std::string& base_link, btMultiBodyDynamicsWorld* world);
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const std::vector<JointInfo>& joints() const { return joints_; }
  int jointIndex(const std::string& name) const;  // -1 if unknown

  // Places the robot: base link (URDF frame) pose and joint positions (missing = 0), at rest.
  void setState(const Eigen::Isometry3d& base_pose, const std::map<std::string, double>& joint_positions);
  void jointState(std::vector<double>& q, std::vector<double>& qd) const;
  // Adds joint torques for the next step (Bullet clears them after each step).
  void addJointTorques(const std::vector<double>& tau);

  Eigen::Isometry3d basePose() const;           // URDF base-link frame in the world
  Eigen::Vector3d baseLinearVelocity() const;   // of the base link origin, world frame
  Eigen::Vector3d baseAngularVelocity() const;  // world frame
  double totalMass() const { return total_mass_; }
  void addBaseWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque);

  // World pose of any URDF link or massless frame; false if unknown.
  bool framePose(const std::string& frame, Eigen::Isometry3d& pose) const;
  // Force at a world point on a link (by URDF name); false if unknown.
  bool applyForce(const std::string& link, const Eigen::Vector3d& force, const Eigen::Vector3d& point);

  bool applyTorque(const std::string& link, const Eigen::Vector3d& torque);  // world frame

  void collectRenderItems(std::vector<RenderItem>& out) const;
  btMultiBody* multiBody() const { return body_; }
  // Multibody link index (-1 = base) of a simulated URDF link; false for frames and unknown names.
  bool linkIndex(const std::string& link, int& index) const;
  Eigen::Isometry3d linkComPose(int link) const;  // Bullet's link frame (at the COM)
  // The URDF name of a multibody link index (-1 = base); "" if out of range.
  std::string linkName(int index) const;

 private:
  struct Frame {
    int link = -1;                                             // multibody link index, -1 = base
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // URDF frame relative to the link's COM frame
  };
  btMultiBodyDynamicsWorld* world_;
  btMultiBody* body_ = nullptr;
  std::vector<btMultiBodyLinkCollider*> colliders_;
  std::vector<btMultiBodyConstraint*> limits_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<JointInfo> joints_;
  std::map<std::string, int> joint_index_;
  std::map<std::string, Frame> frames_;
  std::map<std::string, int> link_index_;            // simulated links only
  std::vector<std::pair<int, VisualPart>> visuals_;  // (link, part relative to the link's COM frame)
  Eigen::Vector3d base_com_offset_ = Eigen::Vector3d::Zero();
  double total_mass_ = 0.0;
};
}  // namespace bullet_sim
