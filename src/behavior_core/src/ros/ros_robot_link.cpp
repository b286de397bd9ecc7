#include "behavior_core/ros/ros_robot_link.h"

#include <cstdio>
#include <deque>
#include <mutex>
#include <unordered_map>

#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace behavior_core {

class TfFrames {
 public:
  tf2_ros::Buffer buffer;

 private:
  tf2_ros::TransformListener listener_{buffer};  // its own thread fills the buffer
};

std::shared_ptr<TfFrames> makeTfFrames() { return std::make_shared<TfFrames>(); }

namespace {

class RosRobotLink : public RobotLink {
 public:
  RosRobotLink(ros::NodeHandle& handle, double max_frame_age, const RobotLinkNames& names,
               std::shared_ptr<TfFrames> frames)
      : max_frame_age_(max_frame_age), names_(names), frames_(std::move(frames)), buffer_(frames_->buffer) {
    const std::string& ns = names_.controller_namespace;
    footsteps_ = handle.advertise<behavior_msgs::FootstepPlan>(ns + "/footsteps", 10);
    body_part_ = handle.advertise<behavior_msgs::BodyPartCommand>(ns + "/body_part_command", 20);
    stop_ = handle.advertise<behavior_msgs::WbcStop>(ns + "/stop", 10);
    status_ = handle.subscribe(ns + "/command_status", 100, &RosRobotLink::onStatus, this);
    limits_ = handle.subscribe(ns + "/walking_limits", 1, &RosRobotLink::onWalkingLimits, this);
    ROS_INFO_STREAM(
        "robot link: commanding the whole-body controller on "
        << ns << "/*, frames from tf2 in '" << kWorldFrame << "'"
        << (names_.robot_frame_prefix.empty() ? "" : ", robot frames under '" + names_.robot_frame_prefix + "'"));
  }

  // The world frame is there before anything is published in it.
  std::string frameProblem(const std::string& frame) const override {
    if (frame == kWorldFrame) return {};
    const std::string used = robotFrame(frame);
    if (!buffer_._frameExists(used)) return "frame '" + frame + "' is not in the tf tree";
    geometry_msgs::TransformStamped transform;
    std::string error;
    return latest(used, transform, error) ? std::string() : error;
  }

  bool lookupPose(const std::string& frame, Eigen::Isometry3d& pose_in_world, std::string& error) const override {
    if (frame == kWorldFrame) {
      pose_in_world = Eigen::Isometry3d::Identity();
      return true;
    }
    geometry_msgs::TransformStamped transform;
    if (!latest(robotFrame(frame), transform, error)) return false;
    pose_in_world = tf2::transformToEigen(transform);
    return true;
  }

  bool controllerListening(CommandTopic topic) const override {
    // Both directions: each connects on its own, and under load one can lag the other by seconds.
    return (topic == CommandTopic::Footsteps ? footsteps_ : body_part_).getNumSubscribers() > 0 &&
           status_.getNumPublishers() > 0;
  }
  std::string commandTopicName(CommandTopic topic) const override {
    return names_.controller_namespace + (topic == CommandTopic::Footsteps ? "/footsteps" : "/body_part_command");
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

  std::optional<behavior_msgs::WalkingLimits> walkingLimits() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return walking_limits_;
  }

 private:
  // The frame this link's robot has under that name: the preview's ghost frame where it exists.
  std::string robotFrame(const std::string& frame) const {
    if (names_.robot_frame_prefix.empty()) return frame;
    std::string prefixed = names_.robot_frame_prefix + frame;
    return buffer_._frameExists(prefixed) ? prefixed : frame;
  }

  // The newest transform from the world to frame. tf2 keeps a frame's last transform for ever once
  // its publisher stops, so one older than max_frame_age_ is refused as stale; static transforms
  // (stamp zero throughout the chain) never are.
  bool latest(const std::string& frame, geometry_msgs::TransformStamped& transform, std::string& error) const {
    try {
      transform = buffer_.lookupTransform(kWorldFrame, frame, ros::Time(0));
    } catch (const tf2::TransformException& exception) {
      error = "cannot resolve frame '" + frame + "' in '" + kWorldFrame + "': " + exception.what();
      return false;
    }
    if (transform.header.stamp.isZero()) return true;
    const double age = (ros::Time::now() - transform.header.stamp).toSec();
    if (age <= max_frame_age_) return true;
    char text[160];
    std::snprintf(text, sizeof(text), "' is stale: its newest transform to '%s' is %.1f s old (limit %.1f s)",
                  kWorldFrame, age, max_frame_age_);
    error = "frame '" + frame + text;
    return false;
  }

  // Callbacks run between ticks: they only store the message.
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

  void onWalkingLimits(const behavior_msgs::WalkingLimits& limits) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!walking_limits_)
      ROS_INFO("robot link: the controller's walking limits arrived on %s/walking_limits",
               names_.controller_namespace.c_str());
    walking_limits_ = limits;
  }

  static constexpr std::size_t kKeptStatuses = 256;

  const double max_frame_age_;
  const RobotLinkNames names_;
  const std::shared_ptr<TfFrames> frames_;
  const tf2_ros::Buffer& buffer_;
  ros::Publisher footsteps_, body_part_, stop_;
  ros::Subscriber status_, limits_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, behavior_msgs::CommandStatus> statuses_;
  std::deque<std::string> order_;
  std::optional<behavior_msgs::WalkingLimits> walking_limits_;
};

}  // namespace

std::unique_ptr<RobotLink> makeRosRobotLink(ros::NodeHandle& node_handle, double max_frame_age,
                                            const RobotLinkNames& names, std::shared_ptr<TfFrames> frames) {
  return std::make_unique<RosRobotLink>(node_handle, max_frame_age, names, frames ? std::move(frames) : makeTfFrames());
}

}  // namespace behavior_core
