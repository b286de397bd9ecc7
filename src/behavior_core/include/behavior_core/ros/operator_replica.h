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

#include <behavior_msgs/AuthorityState.h>
#include <behavior_msgs/EditRefusal.h>
#include <behavior_msgs/TreeSnapshot.h>

#include "behavior_core/node_type_registry.h"
#include "behavior_core/ros/peer_clock_sync.h"
#include "behavior_core/sync/replica_tree.h"

namespace behavior_core {

class OperatorReplica {
 public:
  // executor: the executor node's name, e.g. "/behavior_executor". operator_id: who this replica
  // edits as; the robot's authority lease is per operator id, so one operator's CLI and panel share
  // it. Empty: defaultOperatorId().
  OperatorReplica(ros::NodeHandle& node_handle, const std::string& executor, const NodeTypeRegistry& registry,
                  std::string operator_id = {});

  // $BEHAVIOR_OPERATOR, else user@host.
  static std::string defaultOperatorId();

  sync::ReplicaTree& replica() { return replica_; }
  std::uint64_t id() const { return id_; }
  const std::string& operatorId() const { return operator_id_; }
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

  // The robot's answer to an undo or redo (behavior_msgs/UndoEdit).
  struct UndoReply {
    bool success = false;
    std::string message;  // what was undone or redone, or why not
    std::string kind, node, field;
    NodeId node_id = 0;
  };
  // Undoes (redo: redoes) this operator's own last edit on the robot, asking for the lease first
  // unless this replica holds it. Every client of one operator id shares that history.
  UndoReply undo(bool redo);
  // The undo call alone, safe to run on any thread (it touches nothing of this replica): a GUI runs
  // it off its own thread, having asked for the lease first.
  std::function<UndoReply()> undoCall(bool redo) const;

  // The robot's edit log at or after since (s since the epoch), one JSON line per entry (edit_log.h).
  bool editLog(double since, std::vector<std::string>& lines, std::string& message);

  // The robot's authority lease (behavior_msgs/OperatorAuthority): edits ask for it themselves
  // when this replica does not hold it, and a holder renews it while it runs; these are the
  // operator's explicit choices. Return success; message is the robot's answer.
  bool requestAuthority(std::string& message);
  bool releaseAuthority(std::string& message);
  bool takeOverAuthority(const std::string& reason, std::string& message);
  bool queryAuthority(std::string& message);
  // The robot's last word on the lease (its ~authority_state, or an answer); empty holder until then.
  const behavior_msgs::AuthorityState& authorityState() const { return authority_; }
  bool holdsAuthority() const;
  void setAuthorityCallback(std::function<void()> callback) { on_authority_ = std::move(callback); }

 private:
  void onSnapshot(const behavior_msgs::TreeSnapshot::ConstPtr& snapshot);
  void onRefusal(const behavior_msgs::EditRefusal::ConstPtr& refusal);
  template <class Service>
  bool call(const std::string& name, Service& service, std::string& message);
  // A structural edit, load or save: asks for the lease first unless this replica holds it.
  template <class Service>
  bool callEdit(const std::string& name, Service& service, std::string& message);
  bool callAuthority(std::uint8_t action, const std::string& reason, std::string& message);
  void adoptAuthorityState(const behavior_msgs::AuthorityState& state);
  void keepAuthority(bool has_writes);

  ros::NodeHandle executor_handle_;
  std::uint64_t id_;
  sync::ReplicaTree replica_;
  std::unique_ptr<PeerClockSync> clock_;
  std::function<void()> on_snapshot_;
  std::string operator_id_;
  behavior_msgs::AuthorityState authority_;
  ros::WallTime authority_received_;  // when authority_ arrived: its expires_in counts from here
  ros::WallTime last_authority_call_;
  std::function<void()> on_authority_;
  ros::Subscriber authority_subscriber_;
  std::vector<behavior_msgs::EditRefusal> refusals_;
  ros::Publisher edits_publisher_;
  ros::Subscriber snapshot_subscriber_;
  ros::Subscriber refusal_subscriber_;
  ros::WallTimer flush_timer_;
};

}  // namespace behavior_core
