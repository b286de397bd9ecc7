#include "behavior_core/sync/robot_tree_sync.h"

#include <nlohmann/json.hpp>

#include "behavior_core/definition_fields.h"
#include "behavior_core/tree_validation.h"
#include "snapshot_conversions.h"

namespace behavior_core::sync {

namespace {

std::string describe(const NodeState& node) {
  return "node " + std::to_string(node.id()) + " (" + node.definition().typeName() + " '" + node.definition().name +
         "')";
}

}  // namespace

RobotTreeSync::RobotTreeSync(BehaviorTree& tree, std::uint64_t robot_id, std::uint64_t instance_id)
    : tree_(tree), robot_id_(robot_id), instance_id_(instance_id) {
  for (int i = 0; i < kRootFieldCount; ++i)
    last_root_values_[i] = rootFieldValue(tree_.controls(), static_cast<RootField>(i));
}

void RobotTreeSync::topologyChanged(double now) {
  metadata_.prune(tree_);
  for (auto it = published_.begin(); it != published_.end();)
    it = tree_.find(it->first) ? std::next(it) : published_.erase(it);
  metadata_.topology = nextRecord(metadata_.topology, robot_id_, now);
  for (NodeState* node : tree_.nodes()) metadata_.of(node->definition());
}

void RobotTreeSync::recordRobotWrites(double now) {
  for (int i = 0; i < kRootFieldCount; ++i) {
    std::string value = rootFieldValue(tree_.controls(), static_cast<RootField>(i));
    if (value == last_root_values_[i]) continue;
    last_root_values_[i] = value;
    metadata_.root_fields[i] = nextRecord(metadata_.root_fields[i], robot_id_, now);
  }
}

void RobotTreeSync::recordRobotFieldWrite(const NodeDefinition& definition, std::size_t field_index, double now) {
  DefinitionRecords& records = metadata_.of(definition);
  if (field_index >= records.fields.size()) return;
  records.fields[field_index] = nextRecord(records.fields[field_index], robot_id_, now);
  ++records.revision;
  tree_.markDefinitionsChanged();
}

std::vector<Refusal> RobotTreeSync::applyEdits(const behavior_msgs::OperatorEdits& edits, double offset, double now,
                                               const std::string& unauthorized) {
  recordRobotWrites(now);  // so an operator's stale write cannot undo what the executor just did
  std::vector<Refusal> refusals;
  for (const auto& write : edits.writes) {
    ModificationRecord incoming = fromMessage(write.record, offset);
    if (incoming.writer != edits.sender_id) {
      refusals.push_back({write.node_id, write.field, "a write must carry its sender's writer id"});
      continue;
    }
    // A write already decided (a resend of it, or an older one from the same writer) is dropped
    // without a word: refusing a resend as stale would report a refusal of an applied edit.
    // After a refusal the operator takes the robot's record back, so its next write of the field
    // carries the refused write's number again, with a later stamp: that one is new.
    DecidedWrite& decided = decided_[{edits.sender_id, write.node_id, write.field}];
    const double operator_stamp = write.record.stamp.toSec();
    if (incoming.number < decided.number ||
        (incoming.number == decided.number && operator_stamp <= decided.operator_stamp))
      continue;
    decided = {incoming.number, operator_stamp};
    if (!unauthorized.empty()) {
      refusals.push_back({write.node_id, write.field, unauthorized});
      continue;
    }
    std::string reason = write.node_id == 0 ? applyRootWrite(write, incoming) : applyNodeWrite(write, incoming);
    if (!reason.empty()) refusals.push_back({write.node_id, write.field, reason});
  }
  if (edits.request_all) send_all_ = true;
  requested_.insert(edits.full_payload_requests.begin(), edits.full_payload_requests.end());
  std::uint64_t& acked = acked_[edits.sender_id];
  if (edits.sequence > acked) acked = edits.sequence;
  return refusals;
}

std::string RobotTreeSync::applyRootWrite(const behavior_msgs::FieldWrite& write, const ModificationRecord& incoming) {
  auto field = rootFieldByName(write.field);
  if (!field) return "the root has no field '" + write.field + "'";
  ModificationRecord& current = metadata_.root_fields[static_cast<int>(*field)];
  if (incoming == current) return {};  // a resend of what is applied
  if (!incomingWins(incoming, current)) {
    return incoming.number < current.number
               ? "stale write: modification " + std::to_string(incoming.number) + " is older than " +
                     std::to_string(current.number)
               : "lost a concurrent write with the same modification number to a later one";
  }
  RootControls proposed = tree_.controls();
  std::string error = setRootField(proposed, *field, write.value_json);
  if (!error.empty()) return error;
  const int leaves = static_cast<int>(tree_.leaves().size());
  if (proposed.nextExecutionIndex > leaves)
    return "next execution index " + std::to_string(proposed.nextExecutionIndex) + " is out of range 0.." +
           std::to_string(leaves);
  const std::string before = rootFieldValue(tree_.controls(), *field);
  tree_.controls() = proposed;
  current = incoming;
  last_root_values_[static_cast<int>(*field)] = rootFieldValue(tree_.controls(), *field);
  applied_.push_back({0, "", write.field, before, last_root_values_[static_cast<int>(*field)]});
  return {};
}

std::string RobotTreeSync::applyNodeWrite(const behavior_msgs::FieldWrite& write, const ModificationRecord& incoming) {
  NodeState* node = tree_.find(write.node_id);
  if (node == nullptr) return "no node with id " + std::to_string(write.node_id);
  if (isRobotOwnedField(write.field)) return "field '" + write.field + "' is robot-owned status and cannot be written";
  NodeDefinition& definition = node->definition();
  const auto& fields = definition.fields().all();
  const std::size_t index = definition.fields().indexOf(write.field);
  if (index == fields.size()) return describe(*node) + " has no field '" + write.field + "'";

  DefinitionRecords& records = metadata_.of(definition);
  ModificationRecord& current = records.fields[index];
  if (incoming == current) return {};
  if (!incomingWins(incoming, current)) {
    return incoming.number < current.number
               ? "stale write: modification " + std::to_string(incoming.number) + " is older than " +
                     std::to_string(current.number)
               : "lost a concurrent write with the same modification number to a later one";
  }
  nlohmann::ordered_json value = nlohmann::ordered_json::parse(write.value_json, nullptr, false);
  if (value.is_discarded()) return "'" + write.value_json + "' is not JSON";

  // References by name must still resolve after the write; the old value comes back otherwise.
  nlohmann::ordered_json previous;
  fields[index]->write(previous);
  const bool names_something =
      fields[index]->name() == "name" || fields[index]->spec().kind == FieldKind::NodeReference;
  std::size_t problems_before = names_something ? validateReferences(*tree_.rootDefinition(), "", "").size() : 0;
  std::string error = fields[index]->read(value);
  if (!error.empty()) return "field '" + write.field + "': " + error;
  if (names_something) {
    auto problems = validateReferences(*tree_.rootDefinition(), "", "");
    if (problems.size() > problems_before) {
      fields[index]->read(previous);
      return "the write would leave a dangling reference: " + problems.back().node_path + ": " +
             problems.back().message;
    }
  }
  current = incoming;
  ++records.revision;
  tree_.markDefinitionsChanged();
  nlohmann::ordered_json after;
  fields[index]->write(after);
  applied_.push_back({write.node_id, definition.name, write.field, previous.dump(), after.dump()});
  return {};
}

void RobotTreeSync::buildSnapshot(behavior_msgs::TreeSnapshot& snapshot, double now, const std::string& behavior_file) {
  recordRobotWrites(now);
  const RootControls& controls = tree_.controls();
  snapshot.sender_id = robot_id_;
  snapshot.instance_id = instance_id_;
  snapshot.sequence = ++sequence_;
  snapshot.stamp.fromSec(now);
  snapshot.automatic_execution = controls.automaticExecution;
  snapshot.next_execution_index = controls.nextExecutionIndex;
  snapshot.manual_step_requested = controls.manualStepRequested;
  snapshot.concurrency_enabled = controls.concurrencyEnabled;
  snapshot.preview_mode = controls.previewMode;
  snapshot.reset_failures_requested = controls.resetFailuresRequested;
  snapshot.root_field_records.clear();
  for (const auto& record : metadata_.root_fields) snapshot.root_field_records.push_back(toMessage(record));

  const auto& nodes = tree_.nodes();
  const auto& leaves = tree_.leaves();
  snapshot.root_id = tree_.root() ? tree_.root()->id() : 0;
  snapshot.next_free_id = tree_.nextFreeId();
  int next = controls.nextExecutionIndex;
  snapshot.next_node_id = next >= 0 && next < static_cast<int>(leaves.size()) ? leaves[next]->id() : 0;
  snapshot.topology_record = toMessage(metadata_.topology);
  snapshot.behavior_file = behavior_file;

  snapshot.ids.resize(nodes.size());
  snapshot.child_counts.resize(nodes.size());
  snapshot.definition_ids.resize(nodes.size());
  snapshot.definition_revisions.resize(nodes.size());
  snapshot.status_bits.resize(nodes.size());
  snapshot.full_payloads.clear();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const NodeState& node = *nodes[i];
    DefinitionRecords& records = metadata_.of(node.definition());
    std::uint8_t status = statusBits(node);
    snapshot.ids[i] = node.id();
    snapshot.child_counts[i] = static_cast<std::uint16_t>(node.children().size());
    snapshot.definition_ids[i] = records.id;
    snapshot.definition_revisions[i] = static_cast<std::uint16_t>(records.revision);
    snapshot.status_bits[i] = status;

    Published& published = published_[node.id()];
    bool full = send_all_ || requested_.count(node.id()) || published.revision != records.revision ||
                published.status != status || published.log_size != node.log.size();
    if (!full) continue;
    published = {records.revision, status, node.log.size()};
    behavior_msgs::NodePayload payload;
    payload.id = node.id();
    payload.definition_id = records.id;
    payload.type = node.definition().typeName();
    payload.file_path = node.definition().filePath();
    payload.definition_json = fieldsToJson(node.definition());
    payload.definition_revision = records.revision;
    for (const auto& record : records.fields) payload.field_records.push_back(toMessage(record));
    payload.children_record = toMessage(records.children);
    payload.cannot_execute_reason = node.leaf.cannotExecuteReason;
    for (const auto& entry : node.log.entries()) {
      behavior_msgs::NodeLogEntry log;
      log.stamp.fromSec(entry.time > 0.0 ? entry.time : 0.0);
      log.level = static_cast<std::uint8_t>(entry.level);
      log.text = entry.text;
      payload.log.push_back(std::move(log));
    }
    snapshot.full_payloads.push_back(std::move(payload));
  }
  send_all_ = false;
  requested_.clear();
  snapshot.acked_senders.clear();
  snapshot.acked_sequences.clear();
  for (const auto& [sender, sequence] : acked_) {
    snapshot.acked_senders.push_back(sender);
    snapshot.acked_sequences.push_back(sequence);
  }
}

}  // namespace behavior_core::sync
