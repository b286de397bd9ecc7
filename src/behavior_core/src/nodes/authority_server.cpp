#include "authority_server.h"

#include <behavior_msgs/AuthorityState.h>

namespace behavior_core {

namespace {
double wallNow() { return ros::WallTime::now().toSec(); }

AuthorityParameters readParameters(ros::NodeHandle& private_handle) {
  AuthorityParameters parameters;
  private_handle.param("authority/lease_duration", parameters.lease_duration, parameters.lease_duration);
  if (private_handle.hasParam("authority/operators") &&
      !private_handle.getParam("authority/operators", parameters.allowlist)) {
    // A malformed allowlist must not open the robot: nobody is permitted until it is fixed.
    ROS_ERROR("~authority/operators must be a list of operator id strings; no operator may edit this robot");
    parameters.allowlist = {"(malformed ~authority/operators)"};
  }
  return parameters;
}
}  // namespace

AuthorityServer::AuthorityServer(ros::NodeHandle& private_handle) {
  AuthorityParameters parameters = readParameters(private_handle);
  authority_ = std::make_unique<OperatorAuthority>(parameters);
  state_publisher_ = private_handle.advertise<behavior_msgs::AuthorityState>("authority_state", 1, true);
  service_ = private_handle.advertiseService("authority", &AuthorityServer::onAuthority, this);
  state_timer_ = private_handle.createWallTimer(ros::WallDuration(1.0),
                                                [this](const ros::WallTimerEvent&) { publishState(false); });
  std::string who = "any operator id";
  if (!parameters.allowlist.empty()) {
    who.clear();
    for (const auto& id : parameters.allowlist) who += (who.empty() ? "" : ", ") + id;
  }
  ROS_INFO_STREAM("authority lease: " << authority_->snapshot(wallNow()).lease_duration << " s, may be held by "
                                      << who);
  publishState(false);
}

std::string AuthorityServer::authorizeEdit(const std::string& operator_id) {
  std::string why = authority_->authorizeEdit(operator_id, wallNow());
  publishState(true);  // a lapse found here is news
  return why;
}

bool AuthorityServer::onAuthority(behavior_msgs::OperatorAuthority::Request& request,
                                  behavior_msgs::OperatorAuthority::Response& response) {
  const double now = wallNow();
  AuthorityDecision decision;
  using Request = behavior_msgs::OperatorAuthority::Request;
  switch (request.action) {
    case Request::REQUEST: decision = authority_->request(request.operator_id, now); break;
    case Request::RENEW: decision = authority_->renew(request.operator_id, now); break;
    case Request::RELEASE: decision = authority_->release(request.operator_id, now); break;
    case Request::TAKE_OVER: decision = authority_->takeOver(request.operator_id, request.reason, now); break;
    case Request::QUERY: decision = {true, "query"}; break;
    default: decision = {false, "unknown authority action " + std::to_string(request.action) + " (0..4)"};
  }
  response.success = decision.granted;
  response.message = decision.message;
  fillState(response.state);
  if (!decision.granted) ROS_WARN_STREAM("authority refused to '" << request.operator_id << "': " << decision.message);
  publishState(true);  // logs what changed
  return true;
}

void AuthorityServer::fillState(behavior_msgs::AuthorityState& state) {
  AuthoritySnapshot snapshot = authority_->snapshot(wallNow());
  state.holder = snapshot.holder;
  state.held_for = snapshot.held_for;
  state.expires_in = snapshot.expires_in;
  state.lease_duration = snapshot.lease_duration;
  state.allowlist = snapshot.allowlist;
  state.last_event = snapshot.last_event;
}

void AuthorityServer::publishState(bool only_if_changed) {
  behavior_msgs::AuthorityState state;
  fillState(state);  // first: it lets a silent holder's lease lapse
  if (only_if_changed && authority_->revision() == published_revision_) return;
  if (authority_->revision() != published_revision_ && !state.last_event.empty())
    ROS_INFO_STREAM("authority: " << state.last_event);
  published_revision_ = authority_->revision();
  state_publisher_.publish(state);
}

}  // namespace behavior_core
