// Publishes /sim/ground_truth/objects (behavior_msgs/SimObjectStateArray): every object's true
// pose, velocity and joint angles, and /sim/ground_truth/contacts (behavior_msgs/SimContactArray):
// what touches what. For tests, scoring and diagnostics only; behaviors must perceive instead.
#pragma once

#include "bullet_sim/physics_world.h"

#include <ros/ros.h>

namespace bullet_sim {
class GroundTruthPublisher {
 public:
  GroundTruthPublisher(ros::NodeHandle& nh, const std::string& world_frame);
  void publish(const PhysicsWorld& world, const ros::Time& stamp);

 private:
  void publishContacts(const PhysicsWorld& world, const ros::Time& stamp);

  ros::Publisher pub_, contacts_pub_;
  std::string world_frame_;
};
}  // namespace bullet_sim
