#pragma once
// Robot side of synchronization: merges operators' field writes into the running tree by the CRDT
// rule, records the robot's own changes, and builds the snapshot published at the sync rate.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include <behavior_msgs/OperatorEdits.h>
#include <behavior_msgs/TreeSnapshot.h>

#include "behavior_core/behavior_tree.h"
#include "behavior_core/sync/tree_sync_metadata.h"

namespace behavior_core::sync {

struct Refusal {
  std::uint32_t node_id = 0;
  std::string field;
  std::string reason;
};

// A write the robot applied, for its edit log: the values are JSON, before and after.
struct AppliedWrite {
  std::uint32_t node_id = 0;  // 0: a root field
  std::string node_name;
  std::string field;
  std::string before;
  std::string after;
};

class RobotTreeSync {
 public:
  RobotTreeSync(BehaviorTree& tree, std::uint64_t robot_id, std::uint64_t instance_id);

  // After the robot replaced or restructured the tree (load, add, remove, move).
  void topologyChanged(double now);
  // Records changes the executor made to root fields since the last call as robot writes.
  void recordRobotWrites(double now);
  // Records that the robot itself changed a declared field of this definition (a mirror, say),
  // so replicas adopt the new value as a write by the robot.
  void recordRobotFieldWrite(const NodeDefinition& definition, std::size_t field_index, double now);
  // Merges one message; operator_clock_offset is the operator's clock minus the robot's. A
  // non-empty unauthorized (the sender does not hold the authority lease) refuses every new write
  // with that reason; its payload requests are still answered and the message acknowledged.
  std::vector<Refusal> applyEdits(const behavior_msgs::OperatorEdits& edits, double operator_clock_offset, double now,
                                  const std::string& unauthorized = {});
  void buildSnapshot(behavior_msgs::TreeSnapshot& snapshot, double now, const std::string& behavior_file);
  // The operators' writes applied since the last call, in order (resends and refusals are not).
  std::vector<AppliedWrite> takeAppliedWrites() { return std::move(applied_); }

  TreeSyncMetadata& metadata() { return metadata_; }

 private:
  std::string applyRootWrite(const behavior_msgs::FieldWrite& write, const ModificationRecord& incoming);
  std::string applyNodeWrite(const behavior_msgs::FieldWrite& write, const ModificationRecord& incoming);

  BehaviorTree& tree_;
  std::uint64_t robot_id_;
  std::uint64_t instance_id_;
  std::uint64_t sequence_ = 0;
  TreeSyncMetadata metadata_;
  std::array<std::string, kRootFieldCount> last_root_values_;
  std::map<std::uint64_t, std::uint64_t> acked_;  // operator -> last applied edits sequence
  // The newest write decided for one (operator, node, field): its modification number and its stamp
  // on the operator's own clock (a resend repeats both exactly).
  struct DecidedWrite {
    std::uint32_t number = 0;
    double operator_stamp = 0.0;
  };
  std::map<std::tuple<std::uint64_t, std::uint32_t, std::string>, DecidedWrite> decided_;
  std::vector<AppliedWrite> applied_;
  bool send_all_ = true;
  std::set<std::uint32_t> requested_;
  struct Published {
    std::uint32_t revision = ~0u;
    std::uint8_t status = 0xff;
    std::size_t log_size = 0;
  };
  std::unordered_map<NodeId, Published> published_;
};

}  // namespace behavior_core::sync
