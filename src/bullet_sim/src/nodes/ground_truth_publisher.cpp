#include "ground_truth_publisher.h"

#include <behavior_msgs/SimContactArray.h>
#include <behavior_msgs/SimObjectStateArray.h>
#include <tf2_eigen/tf2_eigen.h>

namespace bullet_sim {
GroundTruthPublisher::GroundTruthPublisher(ros::NodeHandle& nh, const std::string& world_frame)
    : pub_(nh.advertise<behavior_msgs::SimObjectStateArray>("sim/ground_truth/objects", 5)),
      contacts_pub_(nh.advertise<behavior_msgs::SimContactArray>("sim/ground_truth/contacts", 5)),
      world_frame_(world_frame) {}

void GroundTruthPublisher::publish(const PhysicsWorld& world, const ros::Time& stamp) {
  publishContacts(world, stamp);
  if (pub_.getNumSubscribers() == 0) return;
  behavior_msgs::SimObjectStateArray msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = world_frame_;
  for (const auto& s : world.objectStates()) {
    behavior_msgs::SimObjectState o;
    o.name = s.name;
    o.type = s.type;
    o.pose = tf2::toMsg(s.pose);
    tf2::toMsg(s.linear_velocity, o.twist.linear);
    tf2::toMsg(s.angular_velocity, o.twist.angular);
    for (const auto& [name, value] : s.joints) {
      o.joint_name.push_back(name);
      o.joint_position.push_back(value);
    }
    o.latched = s.latched;
    o.held_by = s.held_by;
    for (const auto& [name, value] : s.parameters) {
      o.parameter_name.push_back(name);
      o.parameter_value.push_back(value);
    }
    msg.objects.push_back(o);
  }
  pub_.publish(msg);
}

void GroundTruthPublisher::publishContacts(const PhysicsWorld& world, const ros::Time& stamp) {
  if (contacts_pub_.getNumSubscribers() == 0) return;
  behavior_msgs::SimContactArray msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = world_frame_;
  for (const auto& c : world.contacts()) {
    behavior_msgs::SimContact contact;
    contact.body_a = c.body_a;
    contact.body_b = c.body_b;
    contact.position = tf2::toMsg(c.point);
    contact.normal_force = c.normal_force;
    contact.points = static_cast<uint32_t>(c.points);
    msg.contacts.push_back(contact);
  }
  contacts_pub_.publish(msg);
}
}  // namespace bullet_sim
