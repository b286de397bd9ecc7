#include "wbc_preview_node.h"

#include <algorithm>

#include <geometry_msgs/TransformStamped.h>
#include <tf2_eigen/tf2_eigen.h>

#include "humanoid_wbc/kinematic_robot.h"
#include "message_conversion.h"
#include "wbc_parameters.h"

namespace humanoid_wbc {

namespace {
// A preview that fell behind (a paused clock, a loaded machine) catches up at most this much
// controller time per update rather than stalling the node.
constexpr double kMaxCatchUp = 0.5;  // s
}  // namespace

WbcPreviewNode::WbcPreviewNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  pnh.param<std::string>("world_frame", world_frame_, "world");
  pnh.param<std::string>("base_frame", base_frame_, "pelvis");
  pnh.param<std::string>("tf_prefix", tf_prefix_, "preview");
  const double control_rate = pnh.param("control_rate", 500.0);
  const double publish_rate = pnh.param("publish_rate", 30.0);
  const double following_rate = pnh.param("following_rate", 10.0);
  if (control_rate <= 0 || publish_rate <= 0 || following_rate <= 0 || tf_prefix_.empty()) {
    ROS_FATAL("wbc_preview: ~control_rate, ~publish_rate and ~following_rate must be positive and ~tf_prefix set");
    return;
  }
  tick_ = 1.0 / control_rate;
  following_period_ = 1.0 / following_rate;
  // The robot's description: the ghost is the same robot under its own tf prefix.
  if (!ros::param::get("/robot_description", urdf_)) {
    ROS_FATAL("wbc_preview: /robot_description is not set");
    return;
  }
  parameters_ = loadControllerParameters(pnh);
  std::string error = checkControllerParameters(parameters_);
  std::unique_ptr<RobotModel> ghost = error.empty() ? RobotModel::fromUrdf(urdf_, base_frame_, &error) : nullptr;
  if (!ghost) {
    ROS_FATAL("wbc_preview: %s", error.c_str());
    return;
  }
  ghost_ = std::move(ghost);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  topics_ = std::make_unique<ControllerTopics>(
      nh, parameters_,
      [this](const FramePose& pose, Eigen::Isometry3d* world, std::string* why) { return resolve(pose, world, why); },
      [this](const std::string& frame) { return frame == world_frame_ || tf_buffer_._frameExists(ghostFrame(frame)); },
      "wbc_preview");
  joint_state_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  robot_joints_sub_ = nh.subscribe("/joint_states", 1, &WbcPreviewNode::onRobotJoints, this);
  reset_sub_ = nh.subscribe("wbc/reset", 5, &WbcPreviewNode::onReset, this);
  timer_ = nh.createTimer(ros::Duration(1.0 / publish_rate), &WbcPreviewNode::update, this);
  ROS_INFO("wbc_preview: kinematic preview on %s, ghost frames '%s/<link>'; following the robot",
           ros::names::resolve(nh.getNamespace(), "wbc").c_str(), tf_prefix_.c_str());
}

void WbcPreviewNode::onRobotJoints(const sensor_msgs::JointState::ConstPtr& msg) { robot_joints_ = msg; }

void WbcPreviewNode::onReset(const std_msgs::Empty::ConstPtr&) {
  if (controller_) ROS_INFO("wbc_preview: reset; the ghost follows the robot again");
  controller_.reset();
}

std::string WbcPreviewNode::ghostFrame(const std::string& frame) const {
  const std::string prefixed = tf_prefix_ + "/" + frame;
  return tf_buffer_._frameExists(prefixed) ? prefixed : frame;
}

bool WbcPreviewNode::resolve(const FramePose& pose, Eigen::Isometry3d* world, std::string* error) const {
  // The world frame is shared; a robot frame is the ghost's (preview/<link>) where tf has it.
  return resolveThroughTf(tf_buffer_, world_frame_, ghostFrame(pose.frame_id), pose, world, error);
}

bool WbcPreviewNode::robotState(MeasuredState* state, std::string* why) {
  if (!robot_joints_) {
    *why = "no /joint_states from the robot yet";
    return false;
  }
  measuredJoints(*robot_joints_, *ghost_, &state_to_model_, state);
  try {
    state->base_pose = tf2::transformToEigen(tf_buffer_.lookupTransform(world_frame_, base_frame_, ros::Time(0)));
  } catch (const tf2::TransformException& e) {
    *why = std::string("no base pose of the robot on tf: ") + e.what();
    return false;
  }
  return true;
}

bool WbcPreviewNode::startFromRobot(double now, std::string* why) {
  MeasuredState robot;
  if (!robotState(&robot, why)) return false;
  std::string error;
  std::unique_ptr<RobotModel> model = RobotModel::fromUrdf(urdf_, base_frame_, &error);
  if (!model) {
    *why = error;
    return false;
  }
  controller_ = std::make_unique<WholeBodyController>(std::move(model), parameters_);
  state_ = kinematicStart(now, robot.base_pose, robot.q);
  // The controller takes its model from the first state it reads: one tick before any command.
  JointTargets targets;
  kinematicStep(*controller_, &state_, tick_, &targets);
  ROS_INFO("wbc_preview: previewing from the robot's pose at (%.2f, %.2f)", robot.base_pose.translation().x(),
           robot.base_pose.translation().y());
  return true;
}

void WbcPreviewNode::update(const ros::TimerEvent&) {
  const ros::Time stamp = ros::Time::now();
  const double now = stamp.toSec();
  ControllerTopics::Inbox inbox = topics_->take();
  const bool commanded = !inbox.commands.empty() || !inbox.plans.empty();
  if (!controller_ && commanded) {
    std::string why;
    if (!startFromRobot(now, &why)) {
      topics_->refuse(inbox, "the preview cannot start: " + why);
      ROS_WARN_THROTTLE(2.0, "wbc_preview: cannot start: %s", why.c_str());
      return;
    }
  }
  if (!controller_) {  // following the robot; a stop has nothing to stop
    if ((stamp - last_ghost_).toSec() < following_period_) return;
    MeasuredState robot;
    std::string why;
    if (!robotState(&robot, &why)) {
      ROS_INFO_THROTTLE(10.0, "wbc_preview: waiting for the robot: %s", why.c_str());
      return;
    }
    publishGhost(robot.base_pose, robot.q, stamp);
    return;
  }
  topics_->apply(inbox, *controller_);
  state_.time = std::max(state_.time, now - kMaxCatchUp);
  JointTargets targets;
  while (state_.time <= now) kinematicStep(*controller_, &state_, tick_, &targets);
  topics_->publishStatuses(*controller_);
  publishGhost(state_.base_pose, state_.q, stamp);
}

void WbcPreviewNode::publishGhost(const Eigen::Isometry3d& base, const Eigen::VectorXd& q, const ros::Time& stamp) {
  last_ghost_ = stamp;
  ghost_->update(base, q);
  std::vector<geometry_msgs::TransformStamped> frames(ghost_->linkCount());
  for (int link = 0; link < ghost_->linkCount(); ++link) {
    frames[link] = tf2::eigenToTransform(ghost_->linkPose(link));
    frames[link].header.stamp = stamp;
    frames[link].header.frame_id = world_frame_;
    frames[link].child_frame_id = tf_prefix_ + "/" + ghost_->linkName(link);
  }
  broadcaster_.sendTransform(frames);
  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  joints.name = ghost_->jointNames();
  joints.position.assign(q.data(), q.data() + q.size());
  joint_state_pub_.publish(joints);
}

}  // namespace humanoid_wbc
