#include "behavior_core/ros/operator_replica.h"

#include <algorithm>

#include <behavior_msgs/AddNode.h>
#include <behavior_msgs/ListBehaviors.h>
#include <behavior_msgs/LoadBehavior.h>
#include <behavior_msgs/MirrorNode.h>
#include <behavior_msgs/MoveNode.h>
#include <behavior_msgs/OperatorEdits.h>
#include <behavior_msgs/RemoveNode.h>
#include <behavior_msgs/SaveBehavior.h>
#include <behavior_msgs/ValidateBehavior.h>

namespace behavior_core {

OperatorReplica::OperatorReplica(ros::NodeHandle& node_handle, const std::string& executor,
                                 const NodeTypeRegistry& registry)
    : executor_handle_(node_handle, executor), id_(randomId()), replica_(registry, id_) {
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
  if (replica_.takeEdits(edits)) edits_publisher_.publish(edits);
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

bool OperatorReplica::add(NodeId parent, int index, const std::string& definition_json, const std::string& file,
                          std::string& message, NodeId* new_id) {
  behavior_msgs::AddNode service;
  service.request.parent_id = parent;
  service.request.index = index;
  service.request.definition_json = definition_json;
  service.request.file = file;
  if (!call("add_node", service, message)) return false;
  message = service.response.message;
  if (new_id) *new_id = service.response.node_id;
  return service.response.success;
}

bool OperatorReplica::remove(NodeId node, std::string& message) {
  behavior_msgs::RemoveNode service;
  service.request.node_id = node;
  if (!call("remove_node", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::move(NodeId node, NodeId new_parent, int index, std::string& message) {
  behavior_msgs::MoveNode service;
  service.request.node_id = node;
  service.request.new_parent_id = new_parent;
  service.request.index = index;
  if (!call("move_node", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::mirror(NodeId node, std::string& message) {
  behavior_msgs::MirrorNode service;
  service.request.node_id = node;
  if (!call("mirror_node", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::load(const std::string& file, std::string& message) {
  behavior_msgs::LoadBehavior service;
  service.request.file = file;
  if (!call("load", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::save(NodeId node, std::string& message) {
  behavior_msgs::SaveBehavior service;
  service.request.node_id = node;
  if (!call("save", service, message)) return false;
  message = service.response.message;
  return service.response.success;
}

bool OperatorReplica::listBehaviors(std::vector<std::string>& files, std::string& message) {
  behavior_msgs::ListBehaviors service;
  if (!call("list_behaviors", service, message)) return false;
  files = service.response.files;
  return true;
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
