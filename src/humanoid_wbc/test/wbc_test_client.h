#pragma once
// What the controller's rostests share: a client that sends behavior_msgs commands the way the
// action nodes do, records every status, and reads the robot's state (tf, and the simulator's
// ground truth, which only tests may use). Waits are on conditions with wall-clock timeouts.

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <behavior_msgs/BodyPartCommand.h>
#include <behavior_msgs/CommandStatus.h>
#include <behavior_msgs/FootstepPlan.h>
#include <behavior_msgs/JointCommand.h>
#include <behavior_msgs/SimObjectStateArray.h>
#include <behavior_msgs/WbcStop.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace humanoid_wbc::test {

class WbcTestClient {
 public:
  WbcTestClient() : listener_(tf_) {
    part_pub_ = nh_.advertise<behavior_msgs::BodyPartCommand>("wbc/body_part_command", 20);
    steps_pub_ = nh_.advertise<behavior_msgs::FootstepPlan>("wbc/footsteps", 20);
    stop_pub_ = nh_.advertise<behavior_msgs::WbcStop>("wbc/stop", 20);
    status_sub_ = nh_.subscribe("wbc/command_status", 200, &WbcTestClient::onStatus, this);
    truth_sub_ = nh_.subscribe("sim/ground_truth/objects", 10, &WbcTestClient::onTruth, this);
    command_sub_ = nh_.subscribe("joint_commands", 10, &WbcTestClient::onCommand, this);
  }

  // True once pred() holds, false after timeout_s of wall time.
  static bool waitFor(const std::function<bool()>& pred, double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      if (pred()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return pred();
  }

  // The controller runs and the subscribers see each other.
  bool waitForController(double timeout_s) {
    return waitFor(
        [this] {
          return commands_seen_ > 50 && part_pub_.getNumSubscribers() > 0 && steps_pub_.getNumSubscribers() > 0 &&
                 stop_pub_.getNumSubscribers() > 0 && tf_.canTransform("world", "left_palm_frame", ros::Time(0));
        },
        timeout_s);
  }

  void send(const behavior_msgs::BodyPartCommand& command) { part_pub_.publish(command); }
  void send(const behavior_msgs::FootstepPlan& plan) { steps_pub_.publish(plan); }
  void stopAll() { stop_pub_.publish(behavior_msgs::WbcStop()); }

  bool hasStatus(const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_.count(id) > 0;
  }
  behavior_msgs::CommandStatus status(const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_[id];
  }
  std::vector<uint8_t> history(const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    return history_[id];
  }
  // Waits until the command reaches a final state; returns it (status stays EXECUTING on timeout).
  behavior_msgs::CommandStatus waitDone(const std::string& id, double timeout_s) {
    waitFor([&] { return hasStatus(id) && status(id).status >= behavior_msgs::CommandStatus::COMPLETED; }, timeout_s);
    return status(id);
  }

  Eigen::Isometry3d framePose(const std::string& frame, const std::string& parent = "world") {
    return tf2::transformToEigen(tf_.lookupTransform(parent, frame, ros::Time(0), ros::Duration(1.0)));
  }
  bool truth(const std::string& name, behavior_msgs::SimObjectState* out) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& object : truth_.objects)
      if (object.name == name) {
        *out = object;
        return true;
      }
    return false;
  }
  double pelvisHeight() { return framePose("pelvis").translation().z(); }
  double lowestPelvisHeight() {
    std::lock_guard<std::mutex> lock(mutex_);
    return lowest_pelvis_;
  }

  static behavior_msgs::BodyPartCommand jointspace(const std::string& id, uint8_t part, const std::vector<double>& q,
                                                   double duration) {
    behavior_msgs::BodyPartCommand c;
    c.command_id = id;
    c.part = part;
    c.mode = behavior_msgs::BodyPartCommand::JOINTSPACE;
    c.joint_positions = q;
    c.duration = duration;
    return c;
  }
  static behavior_msgs::BodyPartCommand taskspace(const std::string& id, uint8_t part, const std::string& frame,
                                                  const Eigen::Isometry3d& pose, double duration) {
    behavior_msgs::BodyPartCommand c;
    c.command_id = id;
    c.part = part;
    c.mode = behavior_msgs::BodyPartCommand::TASKSPACE;
    geometry_msgs::PoseStamped goal;
    goal.header.frame_id = frame;
    goal.pose = tf2::toMsg(pose);
    c.waypoints = {goal};
    c.duration = duration;
    return c;
  }

 private:
  void onStatus(const behavior_msgs::CommandStatus::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_[msg->command_id] = *msg;
    auto& h = history_[msg->command_id];
    if (h.empty() || h.back() != msg->status) h.push_back(msg->status);
  }
  void onTruth(const behavior_msgs::SimObjectStateArray::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    truth_ = *msg;
    for (const auto& object : msg->objects)
      if (object.name == "robot" && commands_seen_ > 50)
        lowest_pelvis_ = std::min(lowest_pelvis_, object.pose.position.z);
  }
  void onCommand(const behavior_msgs::JointCommand::ConstPtr&) { ++commands_seen_; }

  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener listener_;
  ros::Publisher part_pub_, steps_pub_, stop_pub_;
  ros::Subscriber status_sub_, truth_sub_, command_sub_;
  std::mutex mutex_;
  std::map<std::string, behavior_msgs::CommandStatus> last_;
  std::map<std::string, std::vector<uint8_t>> history_;
  behavior_msgs::SimObjectStateArray truth_;
  double lowest_pelvis_ = 1e9;
  std::atomic<long> commands_seen_{0};
};

// The one client of a test process: its tests run in order on one robot.
inline WbcTestClient& client() {
  static WbcTestClient instance;
  return instance;
}

}  // namespace humanoid_wbc::test
