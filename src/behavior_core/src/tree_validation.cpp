#include "behavior_core/tree_validation.h"

#include <filesystem>
#include <map>
#include <set>
#include <vector>

#include "behavior_core/execute_after.h"

namespace behavior_core {

namespace {

struct Located {
  const NodeDefinition* node;
  std::string file;
  std::string path;
};

// Walks the tree as it executes: a shared definition appears once per reference.
void walk(const NodeDefinition& node, std::size_t index, const std::string& file, const std::string& parent_path,
          const std::string& behaviors_root, bool is_top, std::vector<Located>& out) {
  std::string here_file = file;
  std::string here_path;
  if (!is_top && !node.filePath().empty()) {
    here_file = (std::filesystem::path(behaviors_root) / node.filePath()).string();
    here_path = nodePathSegment(node, 0);
  } else {
    here_path = (parent_path.empty() ? "" : parent_path + "/") + nodePathSegment(node, index);
  }
  out.push_back({&node, here_file, here_path});
  for (std::size_t i = 0; i < node.children().size(); ++i)
    walk(*node.children()[i], i, here_file, here_path, behaviors_root, false, out);
}

}  // namespace

std::string nodePathSegment(const NodeDefinition& node, std::size_t index_in_parent) {
  return node.name.empty() ? "#" + std::to_string(index_in_parent) : node.name;
}

std::vector<Problem> validateReferences(const NodeDefinition& root, const std::string& top_label,
                                        const std::string& behaviors_root) {
  std::vector<Located> nodes;
  walk(root, 0, top_label, "", behaviors_root, true, nodes);

  std::map<std::string, std::set<const NodeDefinition*>> definitions_by_name;
  for (const auto& located : nodes) definitions_by_name[located.node->name].insert(located.node);
  auto ambiguity = [&](const std::string& name) -> std::string {
    auto count = definitions_by_name[name].size();
    return count > 1 ? "'" + name + "' is ambiguous: " + std::to_string(count) + " nodes have that name" : "";
  };

  std::vector<Problem> problems;
  std::set<std::pair<const NodeDefinition*, std::string>> reported;
  auto report = [&](const Located& at, const std::string& message) {
    if (reported.insert({at.node, message}).second) problems.push_back({at.file, 0, 0, at.path, message});
  };

  std::vector<std::string> leaf_names;  // the leaves before the current node, depth-first
  for (const auto& located : nodes) {
    const NodeDefinition& node = *located.node;
    for (const auto& field : node.fields().all()) {
      if (field->spec().kind != FieldKind::NodeReference) continue;
      const auto* bound = dynamic_cast<const BoundField<std::string>*>(field.get());
      if (bound == nullptr) continue;
      const std::string& target = bound->value();
      if (field->name() == "executeAfter") {
        const ExecuteAfterTarget resolved =
            resolveExecuteAfter(target, static_cast<int>(leaf_names.size()),
                                [&leaf_names](int j) -> const std::string& { return leaf_names[j]; });
        if (!resolved.named) continue;
        if (!resolved.problem.empty())
          report(located, resolved.problem);
        else if (auto message = ambiguity(target); !message.empty())
          report(located, "executeAfter " + message);
      } else {
        if (target.empty()) {
          // An optional reference may name none (DoorRoute: no behavior for that door kind).
          if (field->spec().required) report(located, "field '" + field->name() + "' names no node");
        } else if (!definitions_by_name.count(target) || definitions_by_name[target].empty()) {
          report(located, "field '" + field->name() + "': no node named '" + target + "'");
        } else if (auto message = ambiguity(target); !message.empty()) {
          report(located, "field '" + field->name() + "': " + message);
        }
      }
    }
    if (node.isLeaf()) leaf_names.push_back(node.name);
  }
  return problems;
}

}  // namespace behavior_core
