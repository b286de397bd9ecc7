#include "behavior_core/ros/operator_replica.h"

#include <algorithm>
#include <cstdlib>

#include <unistd.h>

#include <behavior_msgs/AddNode.h>
#include <behavior_msgs/GetEditLog.h>
#include <behavior_msgs/ListBehaviors.h>
#include <behavior_msgs/LoadBehavior.h>
#include <behavior_msgs/MirrorNode.h>
#include <behavior_msgs/MoveNode.h>
#include <behavior_msgs/OperatorAuthority.h>
#include <behavior_msgs/OperatorEdits.h>
#include <behavior_msgs/RemoveNode.h>
#include <behavior_msgs/SaveBehavior.h>
#include <behavior_msgs/UndoEdit.h>
#include <behavior_msgs/ValidateBehavior.h>

namespace behavior_core {

namespace {
using AuthorityRequest = behavior_msgs::OperatorAuthority::Request;
// A refused request is not repeated faster than this while field writes keep coming.
constexpr double kAuthorityRetryPeriod = 1.0;
}  // namespace

std::string OperatorReplica::defaultOperatorId() {
  if (const char* configured = std::getenv("BEHAVIOR_OPERATOR"); configured && *configured) return configured;
  const char* user = std::getenv("USER");
  char host[256] = "localhost";
  gethostname(host, sizeof(host) - 1);
  return std::string(user && *user ? user : "operator") + "@" + host;
}

OperatorReplica::OperatorReplica(ros::NodeHandle& node_handle, const std::string& executor,
                                 const NodeTypeRegistry& registry, std::string operator_id)
    : executor_handle_(node_handle, executor),
      id_(randomId()),
      replica_(registry, id_),
      operator_id_(operator_id.empty() ? defaultOperatorId() : std::move(operator_id)) {
  authority_subscriber_ = executor_handle_.subscribe<behavior_msgs::AuthorityState>(
      "authority_state", 1,
      [this](const behavior_msgs::AuthorityState::ConstPtr& state) { adoptAuthorityState(*state); });
  clock_ = std::make_unique<PeerClockSync>(executor_handle_, "clock", id_);
  edits_publisher_ = executor_handle_.advertise<behavior_msgs::OperatorEdits>("operator_edits", 20);
  snapshot_subscriber_ = executor_handle_.subscribe("tree_state", 5, &OperatorReplica::onSnapshot, this,
                                                    ros::TransportHints().tcpNoDelay());
  refusal_subscriber_ = executor_handle_.subscribe("edit_refusals", 50, &OperatorReplica::onRefusal, this);
  // Resends what the robot has not acknowledged; a dropped message costs one period.
  flush_timer_ =
      executor_handle_.createWallTimer(ros::WallDuration(1.0 / 30.0), [this](const ros::WallTimerEvent&) { flush(); });
}

void OperatorReplica::onSnapshot(const behavior_msgs::TreeSnapshot::ConstPtr& snapshot) {
  replica_.applySnapshot(*snapshot, clock_->offset(snapshot->sender_id));
  flush();  // answer missing data at once
  if (on_snapshot_) on_snapshot_();
}

void OperatorReplica::onRefusal(const behavior_msgs::EditRefusal::ConstPtr& refusal) {
  if (refusal->sender_id == id_) refusals_.push_back(*refusal);
}

void OperatorReplica::flush() {
  behavior_msgs::OperatorEdits edits;
  const bool has_edits = replica_.takeEdits(edits);
  keepAuthority(has_edits && !edits.writes.empty());
  if (!has_edits) return;
  edits.operator_id = operator_id_;
  edits_publisher_.publish(edits);
}

void OperatorReplica::adoptAuthorityState(const behavior_msgs::AuthorityState& state) {
  authority_ = state;
  authority_received_ = ros::WallTime::now();
  if (on_authority_) on_authority_();
}

bool OperatorReplica::holdsAuthority() const {
  // The robot's expiry, less a margin for the trip: a lease about to lapse is renewed, not trusted.
  return authority_.holder == operator_id_ &&
         ros::WallTime::now().toSec() < authority_received_.toSec() + authority_.expires_in - 0.5;
}

// Field writes ask for a free lease (at most one call a second); a holder renews a third
// of the way through its lease, so it keeps the lease for as long as this replica runs.
void OperatorReplica::keepAuthority(bool has_writes) {
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_authority_call_).toSec() < kAuthorityRetryPeriod) return;
  std::string message;
  if (authority_.holder == operator_id_) {
    if (!holdsAuthority() || (now - authority_received_).toSec() > authority_.lease_duration / 3.0)
      callAuthority(AuthorityRequest::RENEW, "", message);
  } else if (has_writes) {
    callAuthority(AuthorityRequest::REQUEST, "", message);
  }
}

bool OperatorReplica::callAuthority(std::uint8_t action, const std::string& reason, std::string& message) {
  last_authority_call_ = ros::WallTime::now();
  behavior_msgs::OperatorAuthority service;
  service.request.operator_id = operator_id_;
  service.request.action = action;
  service.request.reason = reason;
  ros::ServiceClient client = executor_handle_.serviceClient<behavior_msgs::OperatorAuthority>("authority");
  if (!client.call(service)) {
    message = "call to " + client.getService() + " failed (is the executor running?)";
    return false;
  }
  adoptAuthorityState(service.response.state);
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::requestAuthority(std::string& message) {
  return callAuthority(AuthorityRequest::REQUEST, "", message);
}
bool OperatorReplica::releaseAuthority(std::string& message) {
  return callAuthority(AuthorityRequest::RELEASE, "", message);
}
bool OperatorReplica::takeOverAuthority(const std::string& reason, std::string& message) {
  return callAuthority(AuthorityRequest::TAKE_OVER, reason, message);
}
bool OperatorReplica::queryAuthority(std::string& message) {
  return callAuthority(AuthorityRequest::QUERY, "", message);
}

bool OperatorReplica::waitForSync(double timeout_s) {
  ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    if (replica_.synchronized() && refusal_subscriber_.getNumPublishers() > 0 &&
        edits_publisher_.getNumSubscribers() > 0)
      return true;
    ros::spinOnce();
    ros::WallDuration(0.002).sleep();
  }
  return replica_.synchronized();
}

std::string OperatorReplica::setField(NodeId node_id, const std::string& field, const std::string& value_json) {
  std::string error = replica_.writeField(node_id, field, value_json, ros::Time::now().toSec());
  if (error.empty()) flush();
  return error;
}

std::string OperatorReplica::setRootField(sync::RootField field, const std::string& value_json) {
  std::string error = replica_.writeRootField(field, value_json, ros::Time::now().toSec());
  if (error.empty()) flush();
  return error;
}

std::vector<std::string> OperatorReplica::waitForApplied(double timeout_s) {
  std::uint64_t first = replica_.lastAckedSequence() + 1;
  ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && replica_.pendingWrites() > 0 && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.002).sleep();
  }
  // Refusals are published before the snapshot that acknowledges them; give them a moment to land.
  ros::WallTime settle = ros::WallTime::now() + ros::WallDuration(0.05);
  while (ros::ok() && ros::WallTime::now() < settle) {
    ros::spinOnce();
    ros::WallDuration(0.002).sleep();
  }
  std::vector<std::string> reasons;
  if (replica_.pendingWrites() > 0)
    reasons.push_back("the robot did not acknowledge the edit within " + std::to_string(timeout_s) + " s");
  for (const auto& refusal : refusals_) {
    bool seen = std::find(reasons.begin(), reasons.end(), refusal.reason) != reasons.end();
    if (refusal.sequence >= first && !seen) reasons.push_back(refusal.reason);  // resends repeat a refusal
  }
  refusals_.clear();
  return reasons;
}

template <class Service>
bool OperatorReplica::call(const std::string& name, Service& service, std::string& message) {
  ros::ServiceClient client = executor_handle_.serviceClient<Service>(name);
  if (!client.waitForExistence(ros::Duration(5.0))) {
    message = "service " + client.getService() + " is not available";
    return false;
  }
  if (!client.call(service)) {
    message = "call to " + client.getService() + " failed";
    return false;
  }
  return true;
}

template <class Service>
bool OperatorReplica::callEdit(const std::string& name, Service& service, std::string& message) {
  if (!holdsAuthority() && !callAuthority(AuthorityRequest::REQUEST, "", message)) return false;
  service.request.operator_id = operator_id_;
  return call(name, service, message);
}

bool OperatorReplica::add(NodeId parent, int index, const std::string& definition_json, const std::string& file,
                          std::string& message, NodeId* new_id) {
  behavior_msgs::AddNode service;
  service.request.parent_id = parent;
  service.request.index = index;
  service.request.definition_json = definition_json;
  service.request.file = file;
  if (!callEdit("add_node", service, message)) return false;
  message = service.response.message;
  if (new_id) *new_id = service.response.node_id;
  return service.response.success;
}

bool OperatorReplica::remove(NodeId node, std::string& message) {
  behavior_msgs::RemoveNode service;
  service.request.node_id = node;
  if (!callEdit("remove_node", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::move(NodeId node, NodeId new_parent, int index, std::string& message) {
  behavior_msgs::MoveNode service;
  service.request.node_id = node;
  service.request.new_parent_id = new_parent;
  service.request.index = index;
  if (!callEdit("move_node", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::mirror(NodeId node, std::string& message) {
  behavior_msgs::MirrorNode service;
  service.request.node_id = node;
  if (!callEdit("mirror_node", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::load(const std::string& file, std::string& message) {
  behavior_msgs::LoadBehavior service;
  service.request.file = file;
  if (!callEdit("load", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::save(NodeId node, std::string& message) {
  behavior_msgs::SaveBehavior service;
  service.request.node_id = node;
  if (!callEdit("save", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::listBehaviors(std::vector<std::string>& files, std::string& message) {
  behavior_msgs::ListBehaviors service;
  if (!call("list_behaviors", service, message)) return false;
  files = service.response.files;
  return true;
}

OperatorReplica::UndoReply OperatorReplica::undo(bool redo) {
  UndoReply reply;
  if (!holdsAuthority() && !callAuthority(AuthorityRequest::REQUEST, "", reply.message)) return reply;
  return undoCall(redo)();
}

std::function<OperatorReplica::UndoReply()> OperatorReplica::undoCall(bool redo) const {
  behavior_msgs::UndoEdit service;
  service.request.operator_id = operator_id_;
  service.request.redo = redo;
  return [name = executor_handle_.resolveName("undo"), service]() mutable {
    UndoReply reply;
    ros::NodeHandle handle;
    ros::ServiceClient client = handle.serviceClient<behavior_msgs::UndoEdit>(name);
    if (!client.waitForExistence(ros::Duration(5.0))) {
      reply.message = "service " + name + " is not available";
    } else if (!client.call(service)) {
      reply.message = "call to " + name + " failed";
    } else {
      reply = {service.response.success != 0, service.response.message, service.response.kind,
               service.response.node,         service.response.field,   service.response.node_id};
    }
    return reply;
  };
}

bool OperatorReplica::editLog(double since, std::vector<std::string>& lines, std::string& message) {
  behavior_msgs::GetEditLog service;
  service.request.since = since;
  if (!call("edit_log", service, message)) return false;
  lines = service.response.lines;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::validate(const std::string& definition_json, const std::string& file,
                               std::vector<std::string>& problems, std::string& message) {
  behavior_msgs::ValidateBehavior service;
  service.request.definition_json = definition_json;
  service.request.file = file;
  if (!call("validate", service, message)) return false;
  problems = service.response.problems;
  return service.response.success;
}

}  // namespace behavior_core
