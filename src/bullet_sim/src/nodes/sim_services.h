// Disturbance and scenario services under /sim/: apply_wrench, apply_impulse, set_object_pose,
// add_object, remove_object, reset. They run in the simulation thread between steps.
#pragma once

#include "bullet_sim/physics_world.h"

#include <behavior_msgs/SimAddObject.h>
#include <behavior_msgs/SimApplyImpulse.h>
#include <behavior_msgs/SimApplyWrench.h>
#include <behavior_msgs/SimRemoveObject.h>
#include <behavior_msgs/SimReset.h>
#include <behavior_msgs/SimSetObjectPose.h>
#include <ros/ros.h>

#include <functional>
#include <memory>

namespace bullet_sim {
class SimServices {
 public:
  // `reset` rebuilds the world (optionally with a new seed) and returns false with a reason.
  using ResetFunction = std::function<bool(bool use_seed, uint32_t seed, std::string* error)>;

  SimServices(ros::NodeHandle& nh, std::unique_ptr<PhysicsWorld>& world, ResetFunction reset);

 private:
  bool applyWrench(behavior_msgs::SimApplyWrench::Request& req, behavior_msgs::SimApplyWrench::Response& res);
  bool applyImpulse(behavior_msgs::SimApplyImpulse::Request& req, behavior_msgs::SimApplyImpulse::Response& res);
  bool setPose(behavior_msgs::SimSetObjectPose::Request& req, behavior_msgs::SimSetObjectPose::Response& res);
  bool addObject(behavior_msgs::SimAddObject::Request& req, behavior_msgs::SimAddObject::Response& res);
  bool removeObject(behavior_msgs::SimRemoveObject::Request& req, behavior_msgs::SimRemoveObject::Response& res);
  bool reset(behavior_msgs::SimReset::Request& req, behavior_msgs::SimReset::Response& res);

  std::unique_ptr<PhysicsWorld>& world_;
  ResetFunction reset_;
  std::vector<ros::ServiceServer> servers_;
};
}  // namespace bullet_sim
