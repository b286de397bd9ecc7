// The `sim` node: owns the physics world and steps it at the physics rate, publishing /clock
// and handing the world to its ROS-facing parts (robot interface, ground truth, camera,
// services) at their own rates in simulated time. Its callbacks (commands, services) go to its
// own queue, drained between steps by the thread that calls run(): the same in the `sim`
// executable and in the `bullet_sim/Sim` nodelet.
#pragma once

#include "bullet_sim/physics_world.h"
#include "bullet_sim/robot_config.h"

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <memory>

namespace bullet_sim {
class RobotInterface;
class GroundTruthPublisher;
class SimServices;
class CameraPublisher;

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~SimNode();
  // Steps until shutdown, stop(), or ~duration of simulated time when set, then logs the achieved
  // speed. Returns true when the duration ran out.
  bool run();
  // From any thread: run() returns after the current step.
  void stop() { stop_requested_ = true; }

 private:
  void waitForController(const ros::Time& stamp);
  void lockstep(const ros::Time& stamp);
  bool reset(bool use_seed, uint32_t seed, std::string* error);
  std::unique_ptr<PhysicsWorld> makeWorld(uint32_t seed) const;
  ros::Time now() const;
  bool running() const { return ros::ok() && !stop_requested_; }

  ros::CallbackQueue queue_;  // declared before the handles that use it: destroyed after them
  ros::NodeHandle nh_, pnh_;
  std::atomic<bool> stop_requested_{false};
  RobotConfig robot_config_;
  WorldDescription nominal_world_;
  uint32_t seed_ = 0;
  PelvisSupport support_;
  std::unique_ptr<PhysicsWorld> world_;
  double time_offset_ = 0.0;  // keeps /clock monotonic across resets
  double dt_ = 0.001;
  double real_time_factor_ = 1.0;
  double duration_ = 0.0;
  bool lockstep_ = false;
  double lockstep_timeout_ = 0.1;
  double lockstep_wait_seconds_ = 0.0;  // wall time spent in lockstep waits, reported at the end
  bool controller_silent_ = false;      // missed a lockstep deadline: free-running until it answers
  ros::Time silent_since_command_;
  bool wait_for_command_ = false;

  ros::Publisher clock_pub_;
  std::unique_ptr<RobotInterface> robot_;
  std::unique_ptr<GroundTruthPublisher> ground_truth_;
  std::unique_ptr<SimServices> services_;
  std::unique_ptr<CameraPublisher> camera_;
  int joint_state_every_ = 2, ground_truth_every_ = 20;
};
}  // namespace bullet_sim
