#include "rviz_behavior_panel/unsaved_changes.h"

#include <set>

#include "rviz_behavior_panel/subtree_json.h"

namespace rviz_behavior_panel {

using behavior_core::BehaviorTree;
using behavior_core::NodeDefinition;

namespace {
// Each file root once, even when it is referenced from several places.
std::vector<const NodeDefinition*> fileRoots(const BehaviorTree& tree) {
  std::vector<const NodeDefinition*> roots;
  std::set<const NodeDefinition*> seen;
  for (const auto* node : tree.nodes()) {
    const NodeDefinition* definition = &node->definition();
    if (!definition->filePath().empty() && seen.insert(definition).second) roots.push_back(definition);
  }
  return roots;
}
}  // namespace

void UnsavedChanges::markSaved(const BehaviorTree& tree) {
  saved_.clear();
  for (const NodeDefinition* root : fileRoots(tree)) saved_[root->filePath()] = subtreeJson(*root);
  dirty_.clear();
  revision_ = tree.revision();
  root_ = tree.rootDefinition().get();
}

const std::vector<const NodeDefinition*>& UnsavedChanges::update(const BehaviorTree& tree) {
  if (tree.rootDefinition().get() != root_) {
    // A new root definition means a behavior was (re)loaded, by any operator: it is as on disk.
    markSaved(tree);
    return dirty_;
  }
  if (tree.revision() == revision_) return dirty_;
  revision_ = tree.revision();
  dirty_.clear();
  for (const NodeDefinition* root : fileRoots(tree)) {
    auto saved = saved_.find(root->filePath());
    // A file that appeared since (inserted by reference) was loaded from disk: not dirty by itself.
    if (saved == saved_.end()) {
      saved_[root->filePath()] = subtreeJson(*root);
      continue;
    }
    if (saved->second != subtreeJson(*root)) dirty_.push_back(root);
  }
  return dirty_;
}

}  // namespace rviz_behavior_panel
