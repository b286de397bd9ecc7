#pragma once
// The robot's kinematics and mass distribution from its URDF (through KDL): a floating base
// (the pelvis) and a tree of revolute joints. update() computes every link pose, the center of
// mass and what the Jacobians need for one configuration; the queries then read that state.
//
// Generalized velocity layout (size 6 + jointCount()): base linear velocity (world), base angular
// velocity (world), then the joint rates in jointNames() order.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <kdl/tree.hpp>

namespace humanoid_wbc {

class RobotModel {
 public:
  // nullptr and *error when the URDF cannot be parsed or lacks base_link.
  static std::unique_ptr<RobotModel> fromUrdf(const std::string& urdf_xml, const std::string& base_link,
                                              std::string* error);

  int jointCount() const { return static_cast<int>(joint_names_.size()); }
  int dofCount() const { return 6 + jointCount(); }
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  int jointIndex(const std::string& name) const;  // -1 when unknown
  int linkIndex(const std::string& name) const;   // -1 when unknown
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  const Eigen::VectorXd& velocityLimits() const { return velocity_limit_; }
  const Eigen::VectorXd& effortLimits() const { return effort_limit_; }
  double mass() const { return total_mass_; }

  void update(const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q);

  const Eigen::Isometry3d& basePose() const { return base_pose_; }
  const Eigen::VectorXd& q() const { return q_; }
  Eigen::Isometry3d linkPose(int link) const;
  const std::string& linkName(int link) const { return links_[link].name; }
  Eigen::Vector3d com() const { return com_; }
  const Eigen::Vector3d& jointAxis(int joint) const { return joint_axis_[joint]; }  // world

  // 6 x dofCount(): linear velocity of the link origin, then angular velocity, both in world.
  void linkJacobian(int link, Eigen::MatrixXd* jacobian) const;
  // 3 x dofCount().
  void comJacobian(Eigen::MatrixXd* jacobian) const;

  // Joint torques that hold the current configuration still against gravity when the given
  // world-frame forces act at the origins of the given links (e.g. the ground on the soles
  // carrying the weight). Torques of joints outside any force's path only carry their subtree.
  Eigen::VectorXd gravityTorques(const std::vector<std::pair<int, Eigen::Vector3d>>& link_forces,
                                 const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81)) const;

  int linkCount() const { return static_cast<int>(links_.size()); }
  // A link's own center of mass (world) and mass.
  Eigen::Vector3d linkCom(int link) const;
  double linkMass(int link) const { return links_[link].mass; }
  // Joint torques that give each link's mass (a point at its center of mass) the world
  // acceleration link_acceleration[link]: what the motors add to move the links beyond them, on
  // top of gravityTorques (link rotational inertia left out).
  Eigen::VectorXd inertialTorques(const std::vector<Eigen::Vector3d>& link_acceleration) const;

  // Integrates a generalized velocity over dt (base twist in world) into base_pose and q.
  static void integrate(const Eigen::VectorXd& velocity, double dt, Eigen::Isometry3d* base_pose, Eigen::VectorXd* q);

 private:
  struct Link {
    std::string name;
    int parent = -1;
    int joint = -1;  // index into joints, -1 for fixed
    KDL::Segment segment;
    double mass = 0.0;
    Eigen::Vector3d cog = Eigen::Vector3d::Zero();  // in the link frame
    std::vector<int> ancestor_joints;               // joints between the base and this link
  };

  RobotModel() = default;
  void addSubtree(const KDL::SegmentMap::const_iterator& element, int parent);

  std::vector<Link> links_;  // parents before children
  std::vector<std::string> joint_names_;
  std::vector<int> joint_link_;  // the link each joint moves
  Eigen::VectorXd lower_, upper_, velocity_limit_, effort_limit_;
  double total_mass_ = 0.0;

  Eigen::Isometry3d base_pose_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_;
  std::vector<Eigen::Isometry3d> link_pose_;
  std::vector<Eigen::Vector3d> joint_axis_, joint_origin_;  // world, by joint
  std::vector<double> subtree_mass_;                        // by link
  std::vector<Eigen::Vector3d> subtree_com_;                // by link, world
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
};

}  // namespace humanoid_wbc
