#pragma once
// Operator side of synchronization: a full local copy of the robot's tree (definitions and states)
// rebuilt from snapshots, with local field edits applied at once and sent until the robot has
// applied them. The robot decides every race; once it acknowledges an edit, its value is final.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <behavior_msgs/OperatorEdits.h>
#include <behavior_msgs/TreeSnapshot.h>

#include "behavior_core/behavior_tree.h"
#include "behavior_core/node_type_registry.h"
#include "behavior_core/sync/root_fields.h"
#include "behavior_core/sync/tree_sync_metadata.h"

namespace behavior_core::sync {

class ReplicaTree {
 public:
  ReplicaTree(const NodeTypeRegistry& registry, std::uint64_t operator_id);

  // robot_clock_offset: the robot's clock minus ours.
  void applySnapshot(const behavior_msgs::TreeSnapshot& snapshot, double robot_clock_offset);
  // The replica holds the whole tree of the last snapshot with current definitions.
  bool synchronized() const { return synchronized_; }
  bool hasSnapshot() const { return instance_id_ != 0; }
  std::uint64_t robotInstance() const { return instance_id_; }
  const std::string& behaviorFile() const { return behavior_file_; }

  BehaviorTree& tree() { return tree_; }
  const TreeSyncMetadata& metadata() const { return metadata_; }
  const BehaviorTree& tree() const { return tree_; }
  // Node by id, or by name when the text is not an id.
  NodeState* findNode(const std::string& id_or_name) const;
  const std::string& cannotExecuteReason(NodeId id) const;

  // Local writes, applied at once and queued for the robot; return the reason when refused.
  std::string writeField(NodeId node_id, const std::string& field, const std::string& value_json, double now);
  std::string writeRootField(RootField field, const std::string& value_json, double now);

  // The next message for the robot; false when there is nothing to send.
  bool takeEdits(behavior_msgs::OperatorEdits& edits);
  // Writes sent but not yet applied by the robot.
  std::size_t pendingWrites() const { return pending_.size(); }
  // The sequence of the last edits message sent, and the last the robot acknowledged.
  std::uint64_t lastSentSequence() const { return sequence_; }
  std::uint64_t lastAckedSequence() const { return acked_; }

 private:
  struct PendingWrite {
    NodeId node_id;  // 0: root field
    std::string field;
    std::string value_json;
    ModificationRecord record;
    // Every message from the first that carries a write carries it until it is settled, and the
    // robot acknowledges the highest sequence it applied: so an acknowledgement at or past the
    // first send means the robot has decided on this write.
    std::uint64_t first_sent_in = 0;
  };
  void reset();
  bool applyTopology(const behavior_msgs::TreeSnapshot& snapshot);
  void applyPayload(const behavior_msgs::NodePayload& payload, double offset);
  bool isPending(NodeId node_id, const std::string& field) const;

  const NodeTypeRegistry& registry_;
  std::uint64_t operator_id_;
  BehaviorTree tree_;
  TreeSyncMetadata metadata_;

  std::uint64_t instance_id_ = 0;
  std::uint64_t last_sequence_ = 0;
  std::string behavior_file_;
  bool synchronized_ = false;
  bool request_all_ = true;
  std::set<std::uint32_t> requests_;

  std::unordered_map<std::uint32_t, NodeDefinition::Ptr> definitions_;   // by the robot's definition id
  std::unordered_map<std::uint32_t, std::uint32_t> definition_of_node_;  // robot node id -> definition id
  std::unordered_map<std::uint32_t, std::uint32_t> known_revision_;      // definition id -> revision held
  std::unordered_map<std::uint32_t, std::string> reasons_;               // node id -> cannot-execute reason
  std::unordered_map<std::uint32_t, std::vector<LogEntry>> logs_;

  std::vector<PendingWrite> pending_;
  std::uint64_t sequence_ = 0;
  std::uint64_t acked_ = 0;
};

}  // namespace behavior_core::sync
