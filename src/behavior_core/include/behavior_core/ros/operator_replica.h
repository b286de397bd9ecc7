#pragma once
// An operator's live copy of the robot's tree over ROS: follows the executor's snapshots, sends
// local field edits (resent until the robot acknowledges them) and calls its structural services.
// The CLI uses it now, the rviz panel later; there is no second protocol.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>

#include <behavior_msgs/EditRefusal.h>
#include <behavior_msgs/TreeSnapshot.h>

#include "behavior_core/node_type_registry.h"
#include "behavior_core/ros/peer_clock_sync.h"
#include "behavior_core/sync/replica_tree.h"

namespace behavior_core {

class OperatorReplica {
 public:
  // executor: the executor node's name, e.g. "/behavior_executor".
  OperatorReplica(ros::NodeHandle& node_handle, const std::string& executor, const NodeTypeRegistry& registry);

  sync::ReplicaTree& replica() { return replica_; }
  std::uint64_t id() const { return id_; }
  // Called after every snapshot is merged.
  void setSnapshotCallback(std::function<void()> callback) { on_snapshot_ = std::move(callback); }

  // Spins until the replica holds the robot's whole tree, or timeout; false on timeout.
  bool waitForSync(double timeout_s);
  // Local write, sent at once. Returns the local refusal reason, or "".
  std::string setField(NodeId node_id, const std::string& field, const std::string& value_json);
  std::string setRootField(sync::RootField field, const std::string& value_json);
  // Spins until the robot has acknowledged everything sent; returns its refusal reasons (empty when
  // all applied), or a timeout message.
  std::vector<std::string> waitForApplied(double timeout_s);
  // Sends pending edits and requests now (also done at the sync rate).
  void flush();

  // Structural services; return the robot's reply message and success.
  bool add(NodeId parent, int index, const std::string& definition_json, const std::string& file, std::string& message,
           NodeId* new_id = nullptr);
  bool remove(NodeId node, std::string& message);
  bool move(NodeId node, NodeId new_parent, int index, std::string& message);
  // Mirrors the node's subtree left <-> right on the robot (behavior_msgs/MirrorNode).
  bool mirror(NodeId node, std::string& message);
  bool load(const std::string& file, std::string& message);
  bool save(NodeId node, std::string& message);
  bool listBehaviors(std::vector<std::string>& files, std::string& message);
  bool validate(const std::string& definition_json, const std::string& file, std::vector<std::string>& problems,
                std::string& message);

 private:
  void onSnapshot(const behavior_msgs::TreeSnapshot::ConstPtr& snapshot);
  void onRefusal(const behavior_msgs::EditRefusal::ConstPtr& refusal);
  template <class Service>
  bool call(const std::string& name, Service& service, std::string& message);

  ros::NodeHandle executor_handle_;
  std::uint64_t id_;
  sync::ReplicaTree replica_;
  std::unique_ptr<PeerClockSync> clock_;
  std::function<void()> on_snapshot_;
  std::vector<behavior_msgs::EditRefusal> refusals_;
  ros::Publisher edits_publisher_;
  ros::Subscriber snapshot_subscriber_;
  ros::Subscriber refusal_subscriber_;
  ros::WallTimer flush_timer_;
};

}  // namespace behavior_core
