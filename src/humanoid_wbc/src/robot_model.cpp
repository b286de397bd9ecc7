#include "humanoid_wbc/robot_model.h"

#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

namespace humanoid_wbc {
namespace {

Eigen::Isometry3d toEigen(const KDL::Frame& frame) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    out.translation()(r) = frame.p(r);
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = frame.M(r, c);
  }
  return out;
}

Eigen::Vector3d toEigen(const KDL::Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

std::unique_ptr<RobotModel> RobotModel::fromUrdf(const std::string& urdf_xml, const std::string& base_link,
                                                 std::string* error) {
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(urdf_xml);
  if (!urdf_model) {
    *error = "the robot description is no valid URDF";
    return nullptr;
  }
  KDL::Tree tree;
  if (!kdl_parser::treeFromUrdfModel(*urdf_model, tree)) {
    *error = "kdl_parser could not build a tree from the URDF";
    return nullptr;
  }
  const auto root = tree.getSegment(base_link);
  if (root == tree.getSegments().end()) {
    *error = "the URDF has no link '" + base_link + "'";
    return nullptr;
  }
  std::unique_ptr<RobotModel> model(new RobotModel());
  model->addSubtree(root, -1);
  const int n = model->jointCount();
  model->lower_.resize(n);
  model->upper_.resize(n);
  model->velocity_limit_.resize(n);
  model->effort_limit_.resize(n);
  for (int j = 0; j < n; ++j) {
    const urdf::JointConstSharedPtr joint = urdf_model->getJoint(model->joint_names_[j]);
    const bool limited = joint->limits && joint->type != urdf::Joint::CONTINUOUS;
    model->lower_(j) = limited ? joint->limits->lower : -1e9;
    model->upper_(j) = limited ? joint->limits->upper : 1e9;
    model->velocity_limit_(j) = joint->limits && joint->limits->velocity > 0 ? joint->limits->velocity : 10.0;
    model->effort_limit_(j) = joint->limits && joint->limits->effort > 0 ? joint->limits->effort : 1e9;
  }
  // KDL drops the root link's inertia; take it from the URDF.
  const urdf::LinkConstSharedPtr root_link = urdf_model->getLink(base_link);
  if (root_link && root_link->inertial) {
    const urdf::Pose& origin = root_link->inertial->origin;
    model->links_[0].mass = root_link->inertial->mass;
    model->links_[0].cog = Eigen::Vector3d(origin.position.x, origin.position.y, origin.position.z);
  }
  for (const Link& link : model->links_) model->total_mass_ += link.mass;
  model->update(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(n));
  return model;
}

void RobotModel::addSubtree(const KDL::SegmentMap::const_iterator& element, int parent) {
  const KDL::TreeElement& tree_element = element->second;
  Link link;
  link.name = element->first;
  link.parent = parent;
  link.segment = GetTreeElementSegment(tree_element);
  const KDL::RigidBodyInertia& inertia = link.segment.getInertia();
  link.mass = inertia.getMass();
  link.cog = toEigen(inertia.getCOG());
  if (parent >= 0) link.ancestor_joints = links_[parent].ancestor_joints;
  if (link.segment.getJoint().getType() != KDL::Joint::None) {
    link.joint = static_cast<int>(joint_names_.size());
    joint_names_.push_back(link.segment.getJoint().getName());
    joint_link_.push_back(static_cast<int>(links_.size()));
    link.ancestor_joints.push_back(link.joint);
  }
  const int index = static_cast<int>(links_.size());
  links_.push_back(link);
  for (const auto& child : GetTreeElementChildren(tree_element)) addSubtree(child, index);
}

int RobotModel::jointIndex(const std::string& name) const {
  for (size_t j = 0; j < joint_names_.size(); ++j)
    if (joint_names_[j] == name) return static_cast<int>(j);
  return -1;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (size_t l = 0; l < links_.size(); ++l)
    if (links_[l].name == name) return static_cast<int>(l);
  return -1;
}

void RobotModel::update(const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q) {
  base_pose_ = base_pose;
  q_ = q;
  const size_t count = links_.size();
  link_pose_.resize(count);
  joint_axis_.resize(joint_names_.size());
  joint_origin_.resize(joint_names_.size());
  subtree_mass_.assign(count, 0.0);
  subtree_com_.assign(count, Eigen::Vector3d::Zero());
  for (size_t l = 0; l < count; ++l) {
    const Link& link = links_[l];
    if (link.parent < 0) {
      // The base link's own segment joint is the tree root's, never a moving joint.
      link_pose_[l] = base_pose;
    } else {
      const Eigen::Isometry3d& parent_pose = link_pose_[link.parent];
      const double angle = link.joint >= 0 ? q(link.joint) : 0.0;
      link_pose_[l] = parent_pose * toEigen(link.segment.pose(angle));
      if (link.joint >= 0) {
        const KDL::Joint& joint = link.segment.getJoint();
        joint_origin_[link.joint] = parent_pose * toEigen(joint.JointOrigin());
        joint_axis_[link.joint] = parent_pose.linear() * toEigen(joint.JointAxis());
      }
    }
    subtree_mass_[l] = link.mass;
    subtree_com_[l] = link.mass * (link_pose_[l] * link.cog);  // weighted sum until normalized
  }
  for (size_t l = count; l-- > 0;) {
    if (links_[l].parent >= 0) {
      subtree_mass_[links_[l].parent] += subtree_mass_[l];
      subtree_com_[links_[l].parent] += subtree_com_[l];
    }
  }
  for (size_t l = 0; l < count; ++l)
    if (subtree_mass_[l] > 0) subtree_com_[l] /= subtree_mass_[l];
  com_ = subtree_com_[0];
}

Eigen::Isometry3d RobotModel::linkPose(int link) const { return link_pose_.at(link); }

void RobotModel::linkJacobian(int link, Eigen::MatrixXd* jacobian) const {
  jacobian->setZero(6, dofCount());
  const Eigen::Vector3d p = link_pose_[link].translation();
  jacobian->block<3, 3>(0, 0).setIdentity();
  jacobian->block<3, 3>(0, 3) = -skew(p - base_pose_.translation());
  jacobian->block<3, 3>(3, 3).setIdentity();
  for (int j : links_[link].ancestor_joints) {
    jacobian->block<3, 1>(0, 6 + j) = joint_axis_[j].cross(p - joint_origin_[j]);
    jacobian->block<3, 1>(3, 6 + j) = joint_axis_[j];
  }
}

void RobotModel::comJacobian(Eigen::MatrixXd* jacobian) const {
  jacobian->setZero(3, dofCount());
  jacobian->block<3, 3>(0, 0).setIdentity();
  jacobian->block<3, 3>(0, 3) = -skew(com_ - base_pose_.translation());
  for (int j = 0; j < jointCount(); ++j) {
    const int l = joint_link_[j];
    jacobian->col(6 + j) = (subtree_mass_[l] / total_mass_) * joint_axis_[j].cross(subtree_com_[l] - joint_origin_[j]);
  }
}

Eigen::VectorXd RobotModel::gravityTorques(const std::vector<std::pair<int, Eigen::Vector3d>>& link_forces,
                                           const Eigen::Vector3d& gravity) const {
  Eigen::VectorXd tau(jointCount());
  for (int j = 0; j < jointCount(); ++j) {
    const int l = joint_link_[j];
    const Eigen::Vector3d& o = joint_origin_[j];
    // Moment about the joint of what the motor must balance: the subtree's weight and the
    // external forces acting on links below the joint.
    Eigen::Vector3d moment = (subtree_com_[l] - o).cross(subtree_mass_[l] * gravity);
    for (const auto& [link, force] : link_forces) {
      const auto& ancestors = links_[link].ancestor_joints;
      if (std::find(ancestors.begin(), ancestors.end(), j) != ancestors.end())
        moment += (link_pose_[link].translation() - o).cross(force);
    }
    tau(j) = -joint_axis_[j].dot(moment);
  }
  return tau;
}

Eigen::Vector3d RobotModel::linkCom(int link) const { return link_pose_[link] * links_[link].cog; }

Eigen::VectorXd RobotModel::inertialTorques(const std::vector<Eigen::Vector3d>& link_acceleration) const {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(jointCount());
  for (int l = 0; l < linkCount(); ++l) {
    if (links_[l].mass <= 0) continue;
    const Eigen::Vector3d force = links_[l].mass * link_acceleration[l];
    const Eigen::Vector3d c = linkCom(l);
    for (int j : links_[l].ancestor_joints) tau(j) += joint_axis_[j].dot((c - joint_origin_[j]).cross(force));
  }
  return tau;
}

void RobotModel::integrate(const Eigen::VectorXd& velocity, double dt, Eigen::Isometry3d* base_pose,
                           Eigen::VectorXd* q) {
  base_pose->translation() += dt * velocity.head<3>();
  const Eigen::Vector3d rotation = dt * velocity.segment<3>(3);
  const double angle = rotation.norm();
  if (angle > 1e-12) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix() * base_pose->linear();
    // Re-orthonormalize so the integration does not drift off SO(3).
    base_pose->linear() = Eigen::Quaterniond(r).normalized().toRotationMatrix();
  }
  *q += dt * velocity.tail(q->size());
}

}  // namespace humanoid_wbc
