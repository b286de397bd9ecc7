#pragma once
// The executor's authority lease on the graph: the ~authority service (request, renew, release,
// take over, query) and the latched ~authority_state topic, around OperatorAuthority on wall time
// (an operator's silence is measured in wall seconds, whatever the sim clock does).
// Parameters: ~authority/lease_duration (s), ~authority/operators (allowlist of operator ids).

#include <memory>
#include <string>

#include <ros/ros.h>

#include <behavior_msgs/OperatorAuthority.h>

#include "behavior_core/operator_authority.h"

namespace behavior_core {

class AuthorityServer {
 public:
  explicit AuthorityServer(ros::NodeHandle& private_handle);

  // "" when operator_id may edit now (renewing its lease), else why not.
  std::string authorizeEdit(const std::string& operator_id);

 private:
  bool onAuthority(behavior_msgs::OperatorAuthority::Request& request,
                   behavior_msgs::OperatorAuthority::Response& response);
  void fillState(behavior_msgs::AuthorityState& state);
  // Publishes at once when the holder changed (and once a second, so expires_in stays current).
  void publishState(bool only_if_changed);

  std::unique_ptr<OperatorAuthority> authority_;
  unsigned published_revision_ = ~0u;
  ros::Publisher state_publisher_;
  ros::ServiceServer service_;
  ros::WallTimer state_timer_;
};

}  // namespace behavior_core
