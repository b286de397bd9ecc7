#include "ros_robot_link.h"

#include <deque>
#include <mutex>
#include <unordered_map>

#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace behavior_nodes_plugins {

namespace {

class RosRobotLink : public RobotLink {
 public:
  RosRobotLink() : listener_(buffer_) {
    ros::NodeHandle handle;
    footsteps_ = handle.advertise<behavior_msgs::FootstepPlan>(topicName(CommandTopic::Footsteps), 10);
    body_part_ = handle.advertise<behavior_msgs::BodyPartCommand>(topicName(CommandTopic::BodyPartCommand), 20);
    stop_ = handle.advertise<behavior_msgs::WbcStop>("/wbc/stop", 10);
    status_ = handle.subscribe("/wbc/command_status", 100, &RosRobotLink::onStatus, this);
    loadMirrorSigns();
    ROS_INFO("behavior actions: commanding the whole-body controller on /wbc/*, frames from tf2 in '%s'", kWorldFrame);
  }

  // The world frame is there before anything is published in it.
  bool hasFrame(const std::string& frame) const override {
    return frame == kWorldFrame || buffer_._frameExists(frame);
  }

  bool lookupPose(const std::string& frame, Eigen::Isometry3d& pose_in_world, std::string& error) const override {
    if (frame == kWorldFrame) {
      pose_in_world = Eigen::Isometry3d::Identity();
      return true;
    }
    try {
      pose_in_world = tf2::transformToEigen(buffer_.lookupTransform(kWorldFrame, frame, ros::Time(0)));
      return true;
    } catch (const tf2::TransformException& exception) {
      error = "cannot resolve frame '" + frame + "' in '" + kWorldFrame + "': " + exception.what();
      return false;
    }
  }

  bool controllerListening(CommandTopic topic) const override {
    return (topic == CommandTopic::Footsteps ? footsteps_ : body_part_).getNumSubscribers() > 0;
  }
  void send(const behavior_msgs::FootstepPlan& plan) override { footsteps_.publish(plan); }
  void send(const behavior_msgs::BodyPartCommand& command) override { body_part_.publish(command); }
  void send(const behavior_msgs::WbcStop& stop) override { stop_.publish(stop); }

  std::optional<behavior_msgs::CommandStatus> latestStatus(const std::string& command_id) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    auto found = statuses_.find(command_id);
    if (found == statuses_.end()) return std::nullopt;
    return found->second;
  }

  WalkingLimits walkingLimits() const override {
    WalkingLimits limits;
    ros::param::getCached("/wbc/walking/max_step_length", limits.max_step_length);
    ros::param::getCached("/wbc/walking/planned_step_length", limits.planned_step_length);
    ros::param::getCached("/wbc/walking/nominal_step_width", limits.nominal_step_width);
    ros::param::getCached("/wbc/walking/max_step_yaw_deg", limits.max_step_yaw_deg);
    ros::param::getCached("/wbc/walking/default_swing_duration", limits.default_swing_duration);
    ros::param::getCached("/wbc/walking/default_transfer_duration", limits.default_transfer_duration);
    ros::param::getCached("/wbc/stance_correction/max_steps", limits.stance_correction_steps);
    ros::param::getCached("/wbc/leg_weight_shift_time", limits.leg_weight_shift_time);
    return limits;
  }

  std::vector<double> jointMirrorSigns(const std::string& group) const override {
    auto found = mirror_signs_.find(group);
    return found == mirror_signs_.end() ? std::vector<double>{} : found->second;
  }

 private:
  // Runs between ticks: only stores the message.
  void onStatus(const behavior_msgs::CommandStatus& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto [entry, inserted] = statuses_.insert_or_assign(status.command_id, status);
    if (!inserted) return;
    order_.push_back(status.command_id);
    // Statuses of long-finished commands are dropped; executors poll theirs within seconds.
    while (order_.size() > kKeptStatuses) {
      statuses_.erase(order_.front());
      order_.pop_front();
    }
  }

  // The executor loads config/robots/<robot>_mirror.yaml as ~mirror_table (behavior_core executor.launch).
  void loadMirrorSigns() {
    XmlRpc::XmlRpcValue groups;
    if (!ros::NodeHandle("~").getParam("mirror_table/joint_groups", groups) ||
        groups.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
      ROS_WARN("behavior actions: no ~mirror_table/joint_groups; right-side presets are unavailable");
      return;
    }
    for (auto& [name, signs] : groups) {
      if (signs.getType() != XmlRpc::XmlRpcValue::TypeArray) continue;
      std::vector<double> values;
      for (int i = 0; i < signs.size(); ++i) {
        const auto type = signs[i].getType();
        if (type == XmlRpc::XmlRpcValue::TypeInt) values.push_back(static_cast<int>(signs[i]));
        else if (type == XmlRpc::XmlRpcValue::TypeDouble) values.push_back(static_cast<double>(signs[i]));
      }
      if (values.size() == static_cast<std::size_t>(signs.size())) mirror_signs_[name] = values;
    }
  }

  static constexpr std::size_t kKeptStatuses = 256;

  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;  // its own thread fills the buffer
  ros::Publisher footsteps_, body_part_, stop_;
  ros::Subscriber status_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, behavior_msgs::CommandStatus> statuses_;
  std::deque<std::string> order_;
  std::unordered_map<std::string, std::vector<double>> mirror_signs_;
};

}  // namespace

std::shared_ptr<RobotLink> makeRosRobotLinkIfRosIsUp() {
  if (!ros::isInitialized()) return nullptr;
  return std::make_shared<RosRobotLink>();
}

}  // namespace behavior_nodes_plugins
