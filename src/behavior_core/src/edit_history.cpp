#include "behavior_core/edit_history.h"

#include <algorithm>
#include <limits>

#include <nlohmann/json.hpp>

namespace behavior_core {

namespace {

constexpr double kNeverMerge = -std::numeric_limits<double>::infinity();

IdTree idsOf(const NodeState& node) {
  IdTree ids{node.id(), {}};
  for (const auto& child : node.children()) ids.children.push_back(idsOf(*child));
  return ids;
}

// Old ids onto the ids of the subtree that took their place, position by position.
void mapIds(const IdTree& old_ids, const NodeState& node, std::map<NodeId, NodeId>& out) {
  if (old_ids.id != node.id()) out[old_ids.id] = node.id();
  const std::size_t count = std::min(old_ids.children.size(), node.children().size());
  for (std::size_t i = 0; i < count; ++i) mapIds(old_ids.children[i], *node.children()[i], out);
}

void remapIds(IdTree& ids, const std::map<NodeId, NodeId>& map) {
  if (auto found = map.find(ids.id); found != map.end()) ids.id = found->second;
  for (auto& child : ids.children) remapIds(child, map);
}

std::string fieldJson(const NodeDefinition& definition, std::size_t index) {
  nlohmann::ordered_json value;
  definition.fields().all()[index]->write(value);
  return value.dump();
}

std::string whatStep(const HistoryStep& step) {
  if (step.kind == "field")
    return step.fields.size() == 1
               ? "the write of '" + step.fields[0].field + "' on " + step.description
               : "the " + std::to_string(step.fields.size()) + " field writes on " + step.description;
  return "the " + step.kind + " of " + step.description;
}

}  // namespace

std::string EditHistory::describe(NodeId id) const {
  const NodeState* node = tree_.find(id);
  return node ? describeNode(*node) : "node " + std::to_string(id);
}

void EditHistory::push(const std::string& operator_id, HistoryStep step) {
  Stacks& stacks = stacks_[operator_id];
  stacks.redo.clear();
  stacks.undo.push_back(std::move(step));
  while (stacks.undo.size() > kMaxSteps) stacks.undo.pop_front();
}

void EditHistory::recordFieldWrite(const std::string& operator_id, const FieldChange& change, double now) {
  if (change.before == change.after) return;  // nothing to undo
  last_writer_[{change.node_id, change.field}] = operator_id;
  Stacks& stacks = stacks_[operator_id];
  if (!stacks.undo.empty() && stacks.redo.empty()) {
    HistoryStep& top = stacks.undo.back();
    if (top.kind == "field" && top.node_id == change.node_id && now - top.time < kMergeSeconds) {
      top.time = now;
      for (auto& field : top.fields) {
        if (field.field != change.field) continue;
        field.after = change.after;
        return;
      }
      top.fields.push_back(change);
      return;
    }
  }
  const NodeState* node = tree_.find(change.node_id);
  HistoryStep step;
  step.kind = "field";
  step.node_id = change.node_id;
  step.node = node ? node->definition().name : "";
  step.description = describe(change.node_id);
  step.fields.push_back(change);
  step.time = now;
  push(operator_id, std::move(step));
}

NodePlace EditHistory::placeOf(NodeId node_id) const {
  NodePlace place;
  const NodeState* node = tree_.find(node_id);
  if (node == nullptr || node->parent() == nullptr) return place;
  const auto& siblings = node->parent()->children();
  place.parent_id = node->parent()->id();
  while (place.index < siblings.size() && siblings[place.index].get() != node) ++place.index;
  place.definition = node->parent()->definition().children()[place.index];
  place.ids = idsOf(*node);
  return place;
}

// A structural step about a node, where it is (was) and, for moves, where it came from.
static HistoryStep structuralStep(const char* kind, NodeId id, NodePlace place, NodePlace from = {}) {
  HistoryStep step;
  step.kind = kind;
  step.node_id = id;
  step.node = place.definition->name;
  step.description =
      "node " + std::to_string(id) + " (" + place.definition->typeName() + " '" + place.definition->name + "')";
  step.place = std::move(place);
  step.from = std::move(from);
  step.time = kNeverMerge;
  return step;
}

void EditHistory::recordAdd(const std::string& operator_id, NodeId added) {
  NodePlace place = placeOf(added);
  if (place.found()) push(operator_id, structuralStep("add", added, std::move(place)));
}

void EditHistory::recordRemove(const std::string& operator_id, NodeId removed, NodePlace was) {
  if (was.found()) push(operator_id, structuralStep("remove", removed, std::move(was)));
}

void EditHistory::recordMove(const std::string& operator_id, NodeId moved, NodePlace was) {
  NodePlace place = placeOf(moved);
  if (was.found() && place.found()) push(operator_id, structuralStep("move", moved, std::move(place), std::move(was)));
}

void EditHistory::recordMirror(const std::string& operator_id, NodeId node_id, const MirrorEditResult& result) {
  const NodeState* node = tree_.find(node_id);
  if (node == nullptr || result.changed_fields.empty()) return;
  // Each changed definition's node in the mirrored subtree.
  std::map<const NodeDefinition*, NodeId> ids;
  std::vector<const NodeState*> pending{node};
  while (!pending.empty()) {
    const NodeState* next = pending.back();
    pending.pop_back();
    ids.emplace(&next->definition(), next->id());
    for (const auto& child : next->children()) pending.push_back(child.get());
  }
  HistoryStep step;
  step.kind = "mirror";
  step.node_id = node_id;
  step.node = node->definition().name;
  step.description = describeNode(*node);
  step.time = kNeverMerge;
  for (std::size_t i = 0; i < result.changed_fields.size(); ++i) {
    const auto& [definition, index] = result.changed_fields[i];
    auto id = ids.find(definition);
    if (id == ids.end() || i >= result.changed_before.size()) continue;
    const std::string field = definition->fields().all()[index]->name();
    step.fields.push_back({id->second, field, result.changed_before[i], fieldJson(*definition, index)});
    last_writer_[{id->second, field}] = operator_id;
  }
  push(operator_id, std::move(step));
}

void EditHistory::clear() {
  stacks_.clear();
  last_writer_.clear();
}

std::size_t EditHistory::undoSteps(const std::string& operator_id) const {
  auto found = stacks_.find(operator_id);
  return found == stacks_.end() ? 0 : found->second.undo.size();
}

std::size_t EditHistory::redoSteps(const std::string& operator_id) const {
  auto found = stacks_.find(operator_id);
  return found == stacks_.end() ? 0 : found->second.redo.size();
}

UndoOutcome EditHistory::step(const std::string& operator_id, bool redo, const UndoHooks& hooks) {
  UndoOutcome outcome;
  const std::string verb = redo ? "redo" : "undo";
  auto found = stacks_.find(operator_id);
  std::deque<HistoryStep>* from = nullptr;
  std::deque<HistoryStep>* to = nullptr;
  if (found != stacks_.end()) {
    from = redo ? &found->second.redo : &found->second.undo;
    to = redo ? &found->second.undo : &found->second.redo;
  }
  if (from == nullptr || from->empty()) {
    outcome.message = "nothing to " + verb + " for operator '" + operator_id + "'";
    return outcome;
  }
  HistoryStep& step = from->back();
  outcome.kind = step.kind;
  outcome.node_id = step.node_id;
  outcome.node = step.node;
  const std::string what = whatStep(step);
  std::string why;
  const bool structural = step.kind == "add" || step.kind == "remove";
  if (step.kind == "move")
    why = moveTo(step, redo ? step.place : step.from, outcome);
  else if (structural && (step.kind == "add") != redo)  // undo an add, redo a remove
    why = takeOut(step, hooks, outcome);
  else if (structural)
    why = putBack(step, outcome);
  else
    why = writeFields(operator_id, step, redo, hooks, outcome);
  if (!why.empty()) {
    outcome.message =
        "cannot " + verb + " " + what + ": " + why + "; it is dropped from the history of '" + operator_id + "'";
    from->pop_back();
    return outcome;
  }
  outcome.ok = true;
  outcome.message = (redo ? "redid " : "undid ") + what + outcome.message;
  outcome.node_id = step.node_id;
  if (const NodeState* node = tree_.find(step.node_id)) {
    outcome.node = node->definition().name;
    step.description = describeNode(*node);  // a subtree put back has new ids
  }
  step.time = kNeverMerge;
  to->push_back(std::move(step));
  from->pop_back();
  return outcome;
}

std::string EditHistory::writeFields(const std::string& operator_id, HistoryStep& step, bool redo,
                                     const UndoHooks& hooks, UndoOutcome& outcome) {
  std::vector<FieldValue> values;
  std::string overwrote;
  for (const auto& change : step.fields) {
    const NodeState* node = tree_.find(change.node_id);
    if (node == nullptr) return "node " + std::to_string(change.node_id) + " is no longer in the tree";
    const auto& fields = node->definition().fields();
    const std::size_t index = fields.indexOf(change.field);
    if (index == fields.all().size()) return describeNode(*node) + " has no field '" + change.field + "' any more";
    const std::string now = fieldJson(node->definition(), index);
    const std::string& expected = redo ? change.before : change.after;
    if (now != expected && overwrote.empty()) {
      auto writer = last_writer_.find({change.node_id, change.field});
      const std::string who =
          writer != last_writer_.end() && writer->second != operator_id ? "'" + writer->second + "'s" : "a";
      overwrote = "; it overwrote " + who + " later value of '" + change.field + "' (" + now + ")";
    }
    if (step.fields.size() == 1) {
      outcome.field = change.field;
      outcome.before = now;
      outcome.after = redo ? change.after : change.before;
    }
    values.push_back({change.node_id, change.field, redo ? change.after : change.before});
  }
  std::vector<std::pair<NodeDefinition*, std::size_t>> changed;
  EditResult result = editor_.setFields(values, &changed);
  if (!result.ok) return result.message;
  for (const auto& [definition, index] : changed)
    if (hooks.field_written) hooks.field_written(*definition, index);
  for (const auto& change : step.fields) last_writer_[{change.node_id, change.field}] = operator_id;
  if (step.fields.size() == 1)
    outcome.message = ": " + outcome.field + " " + outcome.before + " -> " + outcome.after + overwrote;
  else
    outcome.message =
        ": " + std::to_string(step.fields.size()) + " fields " + (redo ? "written again" : "restored") + overwrote;
  return {};
}

std::string EditHistory::takeOut(HistoryStep& step, const UndoHooks& hooks, UndoOutcome& outcome) {
  NodeState* node = tree_.find(step.node_id);
  if (node == nullptr) return describe(step.node_id) + " is no longer in the tree";
  NodePlace place = placeOf(step.node_id);
  if (!place.found()) return "the root cannot be removed";
  if (hooks.removing) hooks.removing(*node);
  EditResult result = editor_.remove(step.node_id);
  if (!result.ok) return result.message;
  step.place = std::move(place);
  outcome.structure_changed = true;
  outcome.message = ": " + result.message;
  return {};
}

std::string EditHistory::putBack(HistoryStep& step, UndoOutcome& outcome) {
  NodeState* parent = tree_.find(step.place.parent_id);
  if (parent == nullptr)
    return "its parent, node " + std::to_string(step.place.parent_id) + ", is no longer in the tree";
  const std::size_t index = std::min(step.place.index, parent->children().size());
  EditResult result = editor_.insert(step.place.parent_id, static_cast<int>(index), step.place.definition);
  if (!result.ok) return result.message;
  // Every history's ids of the subtree follow it to its new ids.
  std::map<NodeId, NodeId> ids;
  if (const NodeState* node = tree_.find(result.node_id)) mapIds(step.place.ids, *node, ids);
  remap(ids);
  outcome.structure_changed = true;
  outcome.message = ": put back as " + describe(result.node_id) + " under " + describe(step.place.parent_id) + " at " +
                    std::to_string(index);
  return {};
}

std::string EditHistory::moveTo(HistoryStep& step, const NodePlace& target, UndoOutcome& outcome) {
  NodeState* node = tree_.find(step.node_id);
  if (node == nullptr) return describe(step.node_id) + " is no longer in the tree";
  NodeState* parent = tree_.find(target.parent_id);
  if (parent == nullptr) return "node " + std::to_string(target.parent_id) + " is no longer in the tree";
  const std::size_t limit = parent->children().size() - (node->parent() == parent ? 1 : 0);
  const std::size_t index = std::min(target.index, limit);
  EditResult result = editor_.move(step.node_id, target.parent_id, static_cast<int>(index));
  if (!result.ok) return result.message;
  outcome.structure_changed = true;
  outcome.message = ": back under " + describe(target.parent_id) + " at " + std::to_string(index);
  return {};
}

void EditHistory::remap(const std::map<NodeId, NodeId>& ids) {
  if (ids.empty()) return;
  auto map = [&](NodeId& id) {
    if (auto found = ids.find(id); found != ids.end()) id = found->second;
  };
  for (auto& [op, stacks] : stacks_) {
    for (auto* steps : {&stacks.undo, &stacks.redo}) {
      for (auto& step : *steps) {
        map(step.node_id);
        for (auto& field : step.fields) map(field.node_id);
        for (auto* place : {&step.place, &step.from}) {
          map(place->parent_id);
          remapIds(place->ids, ids);
        }
      }
    }
  }
  std::map<std::pair<NodeId, std::string>, std::string> writers;
  for (auto& [key, writer] : last_writer_) {
    auto found = ids.find(key.first);
    writers[{found != ids.end() ? found->second : key.first, key.second}] = writer;
  }
  last_writer_ = std::move(writers);
}

}  // namespace behavior_core
