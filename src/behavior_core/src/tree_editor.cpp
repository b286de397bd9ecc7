#include "behavior_core/tree_editor.h"

#include <algorithm>
#include <functional>

#include <nlohmann/json.hpp>

#include "behavior_core/tree_validation.h"

namespace behavior_core {

namespace {

std::string range(std::size_t size) { return "0.." + std::to_string(size) + " (or -1 for the end)"; }

// True when target is definition or lies anywhere below it (through shared definitions too).
bool reaches(const NodeDefinition& definition, const NodeDefinition* target) {
  if (&definition == target) return true;
  for (const auto& child : definition.children())
    if (reaches(*child, target)) return true;
  return false;
}

NodeDefinition::Ptr findFileDefinition(const NodeDefinition::Ptr& node, const std::string& path) {
  if (!node) return nullptr;
  if (node->filePath() == path) return node;
  for (const auto& child : node->children())
    if (auto found = findFileDefinition(child, path)) return found;
  return nullptr;
}

// Every definition of a subtree that lives in the same file as its root, with each field's JSON.
using FieldValues = std::vector<std::pair<NodeDefinition*, std::vector<nlohmann::ordered_json>>>;
void collectSameFile(NodeDefinition& node, bool is_root, FieldValues& out) {
  if (!is_root && !node.filePath().empty()) return;
  std::vector<nlohmann::ordered_json> values;
  for (const auto& field : node.fields().all()) field->write(values.emplace_back());
  out.emplace_back(&node, std::move(values));
  for (const auto& child : node.children()) collectSameFile(*child, false, out);
}

void restore(const FieldValues& values) {
  for (const auto& [definition, fields] : values)
    for (std::size_t i = 0; i < fields.size(); ++i) definition->fields().all()[i]->read(fields[i]);
}

std::size_t positionInParent(const NodeState& node) {
  const auto& siblings = node.parent()->children();
  for (std::size_t i = 0; i < siblings.size(); ++i)
    if (siblings[i].get() == &node) return i;
  return siblings.size();
}

}  // namespace

std::string describeNode(const NodeState& node) {
  return "node " + std::to_string(node.id()) + " (" + node.definition().typeName() + " '" + node.definition().name +
         "')";
}

std::vector<Problem> TreeEditor::treeProblems() const {
  return validateReferences(*tree_.rootDefinition(), "tree", files_.root().string());
}

EditResult TreeEditor::commit(const std::function<void()>& undo, NodeId focus) {
  // Checked on the definitions alone, so a refused edit never touches the states or their ids.
  auto problems = treeProblems();
  if (!problems.empty()) {
    undo();
    const Problem& problem = problems.front();
    return EditResult::refused("the edit would leave " + problem.node_path + ": " + problem.message);
  }
  tree_.rebuild();
  return {true, "ok", focus};
}

std::string TreeEditor::checkPlace(NodeId parent_id, int index) const {
  NodeState* parent = tree_.find(parent_id);
  if (parent == nullptr) return "no node with id " + std::to_string(parent_id);
  if (parent->isLeaf()) return describeNode(*parent) + " is a leaf and cannot have children";
  const auto& children = parent->definition().children();
  if (index < -1 || index > static_cast<int>(children.size()))
    return "index " + std::to_string(index) + " is out of range " + range(children.size());
  return {};
}

EditResult TreeEditor::add(NodeId parent_id, int index, const std::string& definition_json, const std::string& file) {
  if (std::string why = checkPlace(parent_id, index); !why.empty()) return EditResult::refused(why);
  if (definition_json.empty() == file.empty())
    return EditResult::refused("give exactly one of a JSON definition or a file");

  NodeDefinition::Ptr added;
  if (!file.empty()) {
    std::string relative, error;
    if (std::filesystem::path(file).is_absolute() || !files_.relativeToRoot(files_.root() / file, relative, error))
      return EditResult::refused(error.empty() ? "file '" + file + "' must be relative to the behaviors root" : error);
    added = findFileDefinition(tree_.rootDefinition(), relative);  // one file, one shared definition
    if (!added) {
      LoadResult loaded = files_.loadRelative(relative);
      if (!loaded.ok()) return EditResult::refused(formatProblems(loaded.problems));
      added = loaded.root;
    }
  } else {
    LoadResult parsed = files_.parse(definition_json, "definition");
    if (!parsed.ok()) return EditResult::refused(formatProblems(parsed.problems));
    added = parsed.root;
  }
  return insert(parent_id, index, added);
}

EditResult TreeEditor::insert(NodeId parent_id, int index, NodeDefinition::Ptr added) {
  if (std::string why = checkPlace(parent_id, index); !why.empty()) return EditResult::refused(why);
  if (!added) return EditResult::refused("no definition to insert");
  NodeState* parent = tree_.find(parent_id);
  if (!added->filePath().empty()) {
    if (auto shared = findFileDefinition(tree_.rootDefinition(), added->filePath())) added = shared;
  }
  if (reaches(*added, &parent->definition()))
    return EditResult::refused("adding '" + (added->filePath().empty() ? added->name : added->filePath()) + "' under " +
                               describeNode(*parent) + " would make a cycle");

  auto& children = parent->definition().children();
  std::size_t at = index < 0 ? children.size() : static_cast<std::size_t>(index);
  children.insert(children.begin() + at, added);
  NodeDefinition* parent_definition = &parent->definition();
  EditResult result = commit(
      [parent_definition, at] { parent_definition->children().erase(parent_definition->children().begin() + at); },
      kInvalidNodeId);
  if (result.ok) {
    // The new state under this parent (a shared parent holds it in several places).
    NodeState* parent_state = tree_.find(parent_id);
    if (parent_state != nullptr && at < parent_state->children().size())
      result.node_id = parent_state->children()[at]->id();
    result.message = "added " + (result.node_id ? describeNode(*tree_.find(result.node_id)) : std::string("node"));
  }
  return result;
}

EditResult TreeEditor::remove(NodeId node_id) {
  NodeState* node = tree_.find(node_id);
  if (node == nullptr) return EditResult::refused("no node with id " + std::to_string(node_id));
  if (node->parent() == nullptr)
    return EditResult::refused("the root cannot be removed; load another behavior instead");
  NodeDefinition* parent_definition = &node->parent()->definition();
  std::size_t at = positionInParent(*node);
  NodeDefinition::Ptr removed = parent_definition->children()[at];
  std::string description = describeNode(*node);
  parent_definition->children().erase(parent_definition->children().begin() + at);
  EditResult result =
      commit([=] { parent_definition->children().insert(parent_definition->children().begin() + at, removed); },
             kInvalidNodeId);
  if (result.ok) result.message = "removed " + description;
  return result;
}

EditResult TreeEditor::move(NodeId node_id, NodeId new_parent_id, int index) {
  NodeState* node = tree_.find(node_id);
  NodeState* new_parent = tree_.find(new_parent_id);
  if (node == nullptr) return EditResult::refused("no node with id " + std::to_string(node_id));
  if (new_parent == nullptr) return EditResult::refused("no node with id " + std::to_string(new_parent_id));
  if (node->parent() == nullptr) return EditResult::refused("the root cannot be moved");
  if (new_parent->isLeaf())
    return EditResult::refused(describeNode(*new_parent) + " is a leaf and cannot have children");
  if (reaches(node->definition(), &new_parent->definition()))
    return EditResult::refused("moving " + describeNode(*node) + " under " + describeNode(*new_parent) +
                               " would make a cycle");

  NodeDefinition* old_parent = &node->parent()->definition();
  NodeDefinition* target = &new_parent->definition();
  std::size_t from = positionInParent(*node);
  NodeDefinition::Ptr moved = old_parent->children()[from];
  std::size_t limit = target->children().size() - (old_parent == target ? 1 : 0);
  if (index < -1 || index > static_cast<int>(limit))
    return EditResult::refused("index " + std::to_string(index) + " is out of range " + range(limit));
  std::size_t to = index < 0 ? limit : static_cast<std::size_t>(index);
  std::string description = describeNode(*node);

  old_parent->children().erase(old_parent->children().begin() + from);
  target->children().insert(target->children().begin() + to, moved);
  EditResult result = commit(
      [=] {
        target->children().erase(target->children().begin() + to);
        old_parent->children().insert(old_parent->children().begin() + from, moved);
      },
      node_id);
  if (result.ok) result.message = "moved " + description;
  return result;
}

MirrorEditResult TreeEditor::mirror(NodeId node_id, const MirrorTable& table) {
  MirrorEditResult result;
  NodeState* node = tree_.find(node_id);
  if (node == nullptr) {
    result.edit = EditResult::refused("no node with id " + std::to_string(node_id));
    return result;
  }
  FieldValues before;
  collectSameFile(node->definition(), true, before);
  // A tree may hold problems an operator's field writes made; the mirror must only add none.
  const std::size_t problems_before = treeProblems().size();
  std::string error = mirrorSubtree(node->definition(), table, &result.kept_files);
  if (error.empty()) {
    auto problems = treeProblems();
    if (problems.size() > problems_before) {
      error =
          "mirroring would leave a dangling reference: " + problems.back().node_path + ": " + problems.back().message;
      restore(before);
    }
  }
  if (!error.empty()) {
    result.edit = EditResult::refused(error);
    return result;
  }
  for (const auto& [definition, values] : before) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      nlohmann::ordered_json after;
      definition->fields().all()[i]->write(after);
      if (after == values[i]) continue;
      result.changed_fields.emplace_back(definition, i);
      result.changed_before.push_back(values[i].dump());
    }
  }
  result.mirrored_nodes = before.size();
  tree_.markDefinitionsChanged();  // names changed: executeAfter and goto targets resolve anew
  result.edit = {true,
                 "mirrored " + std::to_string(result.changed_fields.size()) + " fields in " +
                     std::to_string(before.size()) + " nodes",
                 node_id};
  for (const auto& file : result.kept_files)
    result.edit.message += "; kept " + file + " (another file: mirror it on its own)";
  return result;
}

EditResult TreeEditor::setFields(const std::vector<FieldValue>& values,
                                 std::vector<std::pair<NodeDefinition*, std::size_t>>* changed) {
  std::vector<nlohmann::ordered_json> previous;
  std::vector<std::pair<NodeDefinition*, std::size_t>> written;
  const std::size_t problems_before = tree_.rootDefinition() ? treeProblems().size() : 0;
  std::string error;
  for (const auto& value : values) {
    NodeState* node = tree_.find(value.node_id);
    if (node == nullptr) {
      error = "no node with id " + std::to_string(value.node_id);
      break;
    }
    NodeDefinition& definition = node->definition();
    const std::size_t index = definition.fields().indexOf(value.field);
    if (index == definition.fields().all().size()) {
      error = describeNode(*node) + " has no field '" + value.field + "'";
      break;
    }
    nlohmann::ordered_json json = nlohmann::ordered_json::parse(value.value_json, nullptr, false);
    if (json.is_discarded()) {
      error = "'" + value.value_json + "' is not JSON";
      break;
    }
    Field& field = *definition.fields().all()[index];
    field.write(previous.emplace_back());
    written.emplace_back(&definition, index);
    if (std::string why = field.read(json); !why.empty()) {
      error = describeNode(*node) + " field '" + value.field + "': " + why;
      break;
    }
  }
  if (error.empty() && tree_.rootDefinition()) {
    auto problems = treeProblems();
    if (problems.size() > problems_before)
      error =
          "the edit would leave a dangling reference: " + problems.back().node_path + ": " + problems.back().message;
  }
  if (!error.empty()) {
    // Back to front, so a field written twice gets its first value back.
    for (std::size_t i = written.size(); i-- > 0;)
      written[i].first->fields().all()[written[i].second]->read(previous[i]);
    return EditResult::refused(error);
  }
  tree_.markDefinitionsChanged();  // names may have changed: executeAfter and goto targets resolve anew
  if (changed) *changed = std::move(written);
  return {true, "ok", kInvalidNodeId};
}

}  // namespace behavior_core
