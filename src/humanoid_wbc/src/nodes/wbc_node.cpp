#include "wbc_node.h"

#include <chrono>

#include <boost/make_shared.hpp>
#include <tf2_eigen/tf2_eigen.h>

#include <std_msgs/Float64MultiArray.h>

#include "humanoid_wbc/balance_monitor.h"
#include "message_conversion.h"
#include "wbc_parameters.h"

namespace humanoid_wbc {

WbcNode::WbcNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  pnh.param<std::string>("world_frame", world_frame_, "world");
  pnh.param<std::string>("base_frame", base_frame_, "pelvis");
  pnh.param("debug", debug_, false);
  std::string urdf;
  if (!nh.getParam("robot_description", urdf)) {
    ROS_FATAL("wbc: /robot_description is not set");
    return;
  }
  std::string error;
  std::unique_ptr<RobotModel> model = RobotModel::fromUrdf(urdf, base_frame_, &error);
  if (!model) {
    ROS_FATAL("wbc: %s", error.c_str());
    return;
  }
  const ControllerParameters parameters = loadControllerParameters(pnh);
  error = checkControllerParameters(parameters);
  if (!error.empty()) {
    ROS_FATAL("wbc: %s", error.c_str());
    return;
  }
  controller_ = std::make_unique<WholeBodyController>(std::move(model), parameters);
  controller_->setFrameResolver(
      [this](const FramePose& pose, Eigen::Isometry3d* world, std::string* why) { return resolve(pose, world, why); });
  joint_names_ = controller_->model().jointNames();
  ros::NodeHandle tf_handle(nh), state_handle(nh), command_handle(nh);
  tf_handle.setCallbackQueue(&tf_queue_);
  state_handle.setCallbackQueue(&state_queue_);
  command_handle.setCallbackQueue(&command_queue_);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, tf_handle, false);
  joint_command_pub_ = nh.advertise<behavior_msgs::JointCommand>("joint_commands", 10);
  balance_pub_ = nh.advertise<std_msgs::Float64MultiArray>("wbc/balance", 50);
  topics_ = std::make_unique<ControllerTopics>(
      command_handle, parameters,
      [this](const FramePose& pose, Eigen::Isometry3d* world, std::string* why) { return resolve(pose, world, why); },
      [this](const std::string& frame) { return frame == world_frame_ || tf_buffer_._frameExists(frame); }, "wbc");
  joint_state_sub_ =
      state_handle.subscribe("joint_states", 1, &WbcNode::onJointState, this, ros::TransportHints().tcpNoDelay());
  control_thread_ = std::thread(&WbcNode::controlLoop, this);
  ROS_INFO("wbc: %d joints, %.1f kg; waiting for /joint_states", controller_->model().jointCount(),
           controller_->model().mass());
}

WbcNode::~WbcNode() {
  shutting_down_ = true;  // the control thread waits at most 0.1 s at a time
  if (control_thread_.joinable()) control_thread_.join();
  if (tick_count_ > 0) ROS_INFO("wbc: %ld ticks, %.0f us per tick on average", tick_count_, tick_us_sum_ / tick_count_);
}

void WbcNode::onJointState(const sensor_msgs::JointState::ConstPtr& msg) { latest_state_ = msg; }

bool WbcNode::resolve(const FramePose& pose, Eigen::Isometry3d* world, std::string* error) const {
  return resolveThroughTf(tf_buffer_, world_frame_, pose.frame_id, pose, world, error);
}

void WbcNode::controlLoop() {
  // This thread's first log, outside console_bridge: a thread's first log4cxx event takes the dynamic
  // loader's lock, and taken inside console_bridge's (a tf2 warning) it deadlocks against a nodelet
  // library loading into this process, whose plugin registration logs through console_bridge.
  ROS_INFO("wbc: control thread running");
  while (!shutting_down_) {
    tf_queue_.callAvailable();
    command_queue_.callAvailable();
    state_queue_.callAvailable(ros::WallDuration(0.1));  // wakes when a joint state arrives
    if (!latest_state_) continue;
    const sensor_msgs::JointState::ConstPtr state = std::move(latest_state_);
    latest_state_.reset();
    tick(*state);
  }
}

void WbcNode::tick(const sensor_msgs::JointState& state) {
  const auto start = std::chrono::steady_clock::now();
  if (state.header.stamp.toSec() <= 0.0) {
    // The simulator holds physics (and reports a not yet settled state) until the first command:
    // hold the home pose until time runs, then start the controller from the real state. No base
    // pose is needed for it (the simulator sends the pose of an instant once).
    JointTargets hold;
    controller_->homeTargets(&hold);
    publishTargets(hold, state.header.stamp);
    return;
  }
  geometry_msgs::TransformStamped base;
  try {
    // The simulator sends the base pose with the joint states; wait briefly (wall time: sim time
    // stands still in lockstep) for the one of this instant, else take the latest.
    const auto deadline = start + std::chrono::milliseconds(3);
    ros::Time lookup_time = state.header.stamp;
    tf_queue_.callAvailable();
    while (!tf_buffer_.canTransform(world_frame_, base_frame_, lookup_time)) {
      const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) {
        lookup_time = ros::Time(0);
        break;
      }
      tf_queue_.callAvailable(ros::WallDuration(left));  // wakes when a transform arrives
    }
    base = tf_buffer_.lookupTransform(world_frame_, base_frame_, lookup_time);
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(2.0, "wbc: no base pose yet (%s)", e.what());
    return;
  }
  MeasuredState measured;
  measuredJoints(state, controller_->model(), &state_to_model_, &measured);
  measured.base_pose = tf2::transformToEigen(base);

  ControllerTopics::Inbox inbox = topics_->take();
  topics_->apply(inbox, *controller_);
  JointTargets targets;
  controller_->update(measured, &targets);

  publishTargets(targets, state.header.stamp);
  if (++balance_ticks_ % 10 == 0 && balance_pub_.getNumSubscribers() > 0) publishBalance();
  if (debug_) {
    const Eigen::Vector3d db = controller_->model().basePose().translation();
    const Eigen::Vector3d mb = measured.base_pose.translation();
    const Eigen::Vector3d dc = controller_->model().com(), rc = controller_->comReference();
    const Eigen::Vector3d mc = controller_->measuredModel().com();
    const Eigen::Vector3d ls =
        controller_->model().linkPose(controller_->model().linkIndex("left_sole_frame")).translation();
    const Eigen::Isometry3d rmp =
        controller_->measuredModel().linkPose(controller_->model().linkIndex("right_sole_frame"));
    const Eigen::Isometry3d lmp =
        controller_->measuredModel().linkPose(controller_->model().linkIndex("left_sole_frame"));
    const Eigen::Vector3d lm = lmp.translation();
    const Eigen::Matrix3d dbr = controller_->model().basePose().linear(), mbr = measured.base_pose.linear();
    ROS_INFO_THROTTLE(0.1, "dbg3 t=%.2f base yaw d %.3f m %.3f roll d %.3f m %.3f walking %d", measured.time,
                      std::atan2(dbr(1, 0), dbr(0, 0)), std::atan2(mbr(1, 0), mbr(0, 0)),
                      std::atan2(dbr(2, 1), dbr(2, 2)), std::atan2(mbr(2, 1), mbr(2, 2)), controller_->walking());
    ROS_INFO_THROTTLE(0.1, "dbg2 t=%.2f rsole m(%.3f %.3f %.3f) yaw L %.3f R %.3f tilt R %.3f %.3f", measured.time,
                      rmp.translation().x(), rmp.translation().y(), rmp.translation().z(),
                      std::atan2(lmp.linear()(1, 0), lmp.linear()(0, 0)),
                      std::atan2(rmp.linear()(1, 0), rmp.linear()(0, 0)), rmp.linear()(2, 0), rmp.linear()(2, 1));
    ROS_INFO_THROTTLE(0.25,
                      "dbg t=%.2f base d(%.3f %.3f %.3f) m(%.3f %.3f %.3f) com d(%.3f %.3f) ref(%.3f %.3f) m(%.3f "
                      "%.3f) lsole d(%.3f %.3f %.3f) m(%.3f %.3f %.3f) solve %.0fus",
                      measured.time, db.x(), db.y(), db.z(), mb.x(), mb.y(), mb.z(), dc.x(), dc.y(), rc.x(), rc.y(),
                      mc.x(), mc.y(), ls.x(), ls.y(), ls.z(), lm.x(), lm.y(), lm.z(),
                      controller_->lastSolveMicroseconds());
  }
  topics_->publishStatuses(*controller_);
  tick_us_sum_ += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  ++tick_count_;
}

void WbcNode::publishTargets(const JointTargets& targets, const ros::Time& stamp) {
  // A fresh message each tick, published by shared pointer: a simulator in the same process
  // (nodelets) gets it without serialization, so it must not change after publishing.
  const auto command = boost::make_shared<behavior_msgs::JointCommand>();
  command->header.stamp = stamp;
  command->name = joint_names_;
  const auto copy = [](const Eigen::VectorXd& v, std::vector<double>* out) {
    out->assign(v.data(), v.data() + v.size());
  };
  copy(targets.position, &command->position);
  copy(targets.velocity, &command->velocity);
  copy(targets.effort, &command->effort);
  copy(targets.kp, &command->kp);
  copy(targets.kd, &command->kd);
  joint_command_pub_.publish(command);
}

void WbcNode::publishBalance() {
  // Diagnostics at 50 Hz (only while someone listens): one array, its labels in the layout.
  std_msgs::Float64MultiArray msg;
  msg.layout.dim.resize(1);
  msg.layout.dim[0].label = BalanceMonitor::labels();
  msg.data = controller_->balance().flatten();
  msg.layout.dim[0].size = msg.data.size();
  msg.layout.dim[0].stride = msg.data.size();
  balance_pub_.publish(msg);
}

}  // namespace humanoid_wbc
