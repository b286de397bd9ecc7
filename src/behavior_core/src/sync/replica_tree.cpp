#include "behavior_core/sync/replica_tree.h"

#include <algorithm>
#include <functional>
#include <unordered_set>

#include <nlohmann/json.hpp>

#include "behavior_core/definition_fields.h"
#include "snapshot_conversions.h"

namespace behavior_core::sync {

namespace {
const std::string kEmpty;
}

ReplicaTree::ReplicaTree(const NodeTypeRegistry& registry, std::uint64_t operator_id)
    : registry_(registry), operator_id_(operator_id) {}

void ReplicaTree::reset() {
  tree_.reset(nullptr);
  metadata_.clear();
  definitions_.clear();
  definition_of_node_.clear();
  known_revision_.clear();
  reasons_.clear();
  logs_.clear();
  pending_.clear();  // edits addressed the previous executor's ids
  last_sequence_ = 0;
  synchronized_ = false;
  request_all_ = true;
  requests_.clear();
}

void ReplicaTree::applySnapshot(const behavior_msgs::TreeSnapshot& snapshot, double offset) {
  if (snapshot.instance_id != instance_id_) {
    reset();  // a restarted executor: start over from its tree
    instance_id_ = snapshot.instance_id;
  }
  // TCPROS delivers one publisher's messages in order, so only a repeat is skipped; trusting a
  // larger-is-newer rule would let one bad sequence number freeze the replica.
  if (snapshot.sequence == last_sequence_) return;
  last_sequence_ = snapshot.sequence;
  behavior_file_ = snapshot.behavior_file;

  for (std::size_t i = 0; i < snapshot.acked_senders.size() && i < snapshot.acked_sequences.size(); ++i) {
    if (snapshot.acked_senders[i] != operator_id_) continue;
    acked_ = std::max<std::uint64_t>(acked_, snapshot.acked_sequences[i]);
  }
  // The robot has applied or refused these; its state is now the truth for them.
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                [this](const PendingWrite& write) {
                                  return write.first_sent_in != 0 && write.first_sent_in <= acked_;
                                }),
                 pending_.end());

  for (const auto& payload : snapshot.full_payloads) applyPayload(payload, offset);
  synchronized_ = applyTopology(snapshot);

  // Root fields: the robot's values, except where our own write is still on its way.
  RootControls& controls = tree_.controls();
  for (int i = 0; i < kRootFieldCount && i < static_cast<int>(snapshot.root_field_records.size()); ++i) {
    RootField field = static_cast<RootField>(i);
    if (isPending(0, rootFieldName(field))) continue;
    metadata_.root_fields[i] = fromMessage(snapshot.root_field_records[i], offset);
  }
  if (!isPending(0, "automaticExecution")) controls.automaticExecution = snapshot.automatic_execution;
  if (!isPending(0, "nextExecutionIndex")) controls.nextExecutionIndex = snapshot.next_execution_index;
  if (!isPending(0, "manualStepRequested")) controls.manualStepRequested = snapshot.manual_step_requested;
  if (!isPending(0, "concurrencyEnabled")) controls.concurrencyEnabled = snapshot.concurrency_enabled;
  if (!isPending(0, "previewMode")) controls.previewMode = snapshot.preview_mode;
  if (!isPending(0, "resetFailures")) controls.resetFailuresRequested = snapshot.reset_failures_requested;

  if (!synchronized_) return;
  const auto& nodes = tree_.nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    NodeState& node = *nodes[i];
    std::uint8_t bits = snapshot.status_bits[i];
    node.isActive = bits & behavior_msgs::TreeSnapshot::STATUS_ACTIVE;
    node.leaf.isNextForExecution = bits & behavior_msgs::TreeSnapshot::STATUS_NEXT;
    node.leaf.canExecute = bits & behavior_msgs::TreeSnapshot::STATUS_CAN_EXECUTE;
    node.leaf.isExecuting = bits & behavior_msgs::TreeSnapshot::STATUS_EXECUTING;
    node.leaf.hasFailed = bits & behavior_msgs::TreeSnapshot::STATUS_FAILED;
    node.leaf.cannotExecuteReason = reasons_[node.id()];
    // A revision we do not hold means a full payload went missing: ask again.
    std::uint32_t definition_id = snapshot.definition_ids[i];
    auto known = known_revision_.find(definition_id);
    bool pending_here = false;
    for (const auto& write : pending_) pending_here = pending_here || write.node_id == node.id();
    if (!pending_here && (known == known_revision_.end() ||
                          static_cast<std::uint16_t>(known->second) != snapshot.definition_revisions[i])) {
      requests_.insert(node.id());
      synchronized_ = false;
    }
  }
}

void ReplicaTree::applyPayload(const behavior_msgs::NodePayload& payload, double offset) {
  NodeDefinition::Ptr& definition = definitions_[payload.definition_id];
  if (!definition || definition->typeName() != payload.type) {
    known_revision_.erase(payload.definition_id);
    definition = registry_.createDefinition(payload.type);
    if (!definition) {
      definitions_.erase(payload.definition_id);
      reasons_[payload.id] = "this operator does not know node type '" + payload.type + "'";
      return;
    }
  }
  definition_of_node_[payload.id] = payload.definition_id;
  reasons_[payload.id] = payload.cannot_execute_reason;
  auto& log = logs_[payload.id];
  log.clear();
  for (const auto& entry : payload.log)
    log.push_back({entry.stamp.toSec(), static_cast<LogLevel>(entry.level), entry.text});
  if (NodeState* state = tree_.find(payload.id)) {
    state->log = LogRing{};
    for (const auto& entry : log) state->log.push(entry.time, entry.level, entry.text);
  }

  auto known = known_revision_.find(payload.definition_id);
  if (known != known_revision_.end() && known->second == payload.definition_revision) return;
  nlohmann::ordered_json fields = nlohmann::ordered_json::parse(payload.definition_json, nullptr, false);
  if (!fields.is_object()) return;

  // Our own writes still on their way keep their local value.
  std::vector<std::pair<Field*, nlohmann::ordered_json>> keep;
  for (const auto& field : definition->fields().all()) {
    if (!isPending(payload.id, field->name())) continue;
    nlohmann::ordered_json value;
    field->write(value);
    keep.emplace_back(field.get(), std::move(value));
  }
  readFields(*definition, fields, false);
  for (auto& [field, value] : keep) field->read(value);
  definition->setFilePath(payload.file_path);
  // With local values kept we do not hold this revision: once our writes are settled, the
  // mismatch fetches the robot's values again (they win if the robot refused ours).
  const std::uint32_t held = keep.empty() ? payload.definition_revision : ~0u;

  DefinitionRecords& records = metadata_.of(*definition);
  for (std::size_t i = 0; i < records.fields.size() && i < payload.field_records.size(); ++i)
    records.fields[i] = fromMessage(payload.field_records[i], offset);
  records.children = fromMessage(payload.children_record, offset);
  records.revision = payload.definition_revision;
  known_revision_[payload.definition_id] = held;
  tree_.markDefinitionsChanged();
}

bool ReplicaTree::applyTopology(const behavior_msgs::TreeSnapshot& snapshot) {
  const auto& ids = snapshot.ids;
  if (ids.size() != snapshot.child_counts.size() || ids.size() != snapshot.status_bits.size() ||
      ids.size() != snapshot.definition_revisions.size() || ids.size() != snapshot.definition_ids.size())
    return false;  // malformed: keep what we have
  if (ids.empty()) {
    if (tree_.root() != nullptr) tree_.reset(nullptr);
    return true;
  }
  // Unchanged layout, each node showing the definition the robot says it shows: nothing to do.
  const auto& nodes = tree_.nodes();
  bool same = nodes.size() == ids.size();
  for (std::size_t i = 0; same && i < ids.size(); ++i) {
    auto definition_id = definition_of_node_.find(ids[i]);
    auto definition =
        definition_id == definition_of_node_.end() ? definitions_.end() : definitions_.find(definition_id->second);
    same = nodes[i]->id() == ids[i] && nodes[i]->children().size() == snapshot.child_counts[i] &&
           definition_id != definition_of_node_.end() && definition_id->second == snapshot.definition_ids[i] &&
           definition != definitions_.end() && definition->second.get() == &nodes[i]->definition();
  }
  if (same) return true;

  // Every node needs its definition before the new layout is applied, all at once.
  bool complete = true;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    auto definition = definition_of_node_.find(ids[i]);
    if (definition == definition_of_node_.end() || definition->second != snapshot.definition_ids[i] ||
        !definitions_.count(definition->second)) {
      requests_.insert(ids[i]);
      complete = false;
    }
  }
  if (!complete) return false;

  // Child lists from the depth-first layout, checked whole before any is applied: ids are unique,
  // leaves have no children, a shared definition has the same children everywhere, and no
  // definition contains itself.
  std::unordered_map<NodeDefinition*, std::vector<NodeDefinition::Ptr>> child_lists;
  std::unordered_set<std::uint32_t> seen_ids;
  std::vector<NodeDefinition*> path;
  std::size_t position = 0;
  bool malformed = false;
  std::function<NodeDefinition::Ptr()> build = [&]() -> NodeDefinition::Ptr {
    if (position >= ids.size() || !seen_ids.insert(ids[position]).second) {
      malformed = true;
      return nullptr;
    }
    std::size_t here = position++;
    NodeDefinition::Ptr definition = definitions_[definition_of_node_[ids[here]]];
    if (std::find(path.begin(), path.end(), definition.get()) != path.end() ||
        (definition->isLeaf() && snapshot.child_counts[here] > 0)) {
      malformed = true;
      return nullptr;
    }
    path.push_back(definition.get());
    std::vector<NodeDefinition::Ptr> children;
    for (std::uint16_t c = 0; c < snapshot.child_counts[here] && !malformed; ++c) children.push_back(build());
    path.pop_back();
    if (malformed || definition->isLeaf()) return definition;
    auto [existing, inserted] = child_lists.try_emplace(definition.get(), children);
    if (!inserted && existing->second != children) malformed = true;
    return definition;
  };
  NodeDefinition::Ptr root = build();
  if (malformed || position != ids.size()) {
    request_all_ = true;  // what we hold cannot be this layout: refresh every definition
    return false;
  }
  for (auto& [definition, children] : child_lists) definition->children() = std::move(children);
  if (tree_.rootDefinition() != root)
    tree_.reset(root);
  else
    tree_.rebuild();
  if (!tree_.adoptIds(ids, snapshot.next_free_id)) return false;
  metadata_.prune(tree_);
  for (NodeState* node : tree_.nodes()) {
    auto log = logs_.find(node->id());
    if (log == logs_.end()) continue;
    node->log = LogRing{};
    for (const auto& entry : log->second) node->log.push(entry.time, entry.level, entry.text);
  }
  return true;
}

bool ReplicaTree::isPending(NodeId node_id, const std::string& field) const {
  for (const auto& write : pending_)
    if (write.node_id == node_id && write.field == field) return true;
  return false;
}

NodeState* ReplicaTree::findNode(const std::string& id_or_name) const {
  if (!id_or_name.empty() && id_or_name.find_first_not_of("0123456789") == std::string::npos) {
    try {
      if (NodeState* node = tree_.find(static_cast<NodeId>(std::stoul(id_or_name)))) return node;
    } catch (const std::exception&) {}
  }
  return tree_.findByName(id_or_name);
}

const std::string& ReplicaTree::cannotExecuteReason(NodeId id) const {
  auto it = reasons_.find(id);
  return it == reasons_.end() ? kEmpty : it->second;
}

std::string ReplicaTree::writeField(NodeId node_id, const std::string& field_name, const std::string& value_json,
                                    double now) {
  NodeState* node = tree_.find(node_id);
  if (node == nullptr) return "no node with id " + std::to_string(node_id);
  if (isRobotOwnedField(field_name)) return "field '" + field_name + "' is robot-owned status and cannot be written";
  const auto& fields = node->definition().fields().all();
  const std::size_t index = node->definition().fields().indexOf(field_name);
  if (index == fields.size()) {
    std::string known;
    for (const auto& field : fields) known += (known.empty() ? "" : ", ") + field->name();
    return node->definition().typeName() + " '" + node->definition().name + "' has no field '" + field_name +
           "' (fields: " + known + ")";
  }
  nlohmann::ordered_json value = nlohmann::ordered_json::parse(value_json, nullptr, false);
  if (value.is_discarded()) return "'" + value_json + "' is not JSON";
  std::string error = fields[index]->read(value);
  if (!error.empty()) return "field '" + field_name + "': " + error;

  DefinitionRecords& records = metadata_.of(node->definition());
  records.fields[index] = nextRecord(records.fields[index], operator_id_, now);
  // Until the robot confirms, our revision is not the robot's: the next payload is taken whole.
  known_revision_[definition_of_node_[node_id]] = ~0u;
  tree_.markDefinitionsChanged();
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                [&](const PendingWrite& w) { return w.node_id == node_id && w.field == field_name; }),
                 pending_.end());
  pending_.push_back({node_id, field_name, value.dump(), records.fields[index], 0});
  return {};
}

std::string ReplicaTree::writeRootField(RootField field, const std::string& value_json, double now) {
  std::string error = setRootField(tree_.controls(), field, value_json);
  if (!error.empty()) return error;
  ModificationRecord& record = metadata_.root_fields[static_cast<int>(field)];
  record = nextRecord(record, operator_id_, now);
  const std::string name = rootFieldName(field);
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                [&](const PendingWrite& w) { return w.node_id == 0 && w.field == name; }),
                 pending_.end());
  pending_.push_back({0, name, rootFieldValue(tree_.controls(), field), record, 0});
  return {};
}

bool ReplicaTree::takeEdits(behavior_msgs::OperatorEdits& edits) {
  if (pending_.empty() && requests_.empty() && !request_all_) return false;
  edits = behavior_msgs::OperatorEdits{};
  edits.sender_id = operator_id_;
  edits.sequence = ++sequence_;
  edits.request_all = request_all_ && !synchronized_;
  for (auto& write : pending_) {
    behavior_msgs::FieldWrite message;
    message.node_id = write.node_id;
    message.field = write.field;
    message.value_json = write.value_json;
    message.record = toMessage(write.record);
    edits.writes.push_back(std::move(message));
    if (write.first_sent_in == 0) write.first_sent_in = sequence_;
  }
  edits.full_payload_requests.assign(requests_.begin(), requests_.end());
  requests_.clear();
  if (synchronized_) request_all_ = false;
  return true;
}

}  // namespace behavior_core::sync
