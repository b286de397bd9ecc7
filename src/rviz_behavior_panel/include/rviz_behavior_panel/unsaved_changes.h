#pragma once
// Which behavior files differ from what was last loaded or saved, for the '*' marks. The snapshot
// does not say whether the robot's copy is saved, so this compares each file root's content with
// the content this panel saw when it joined, loaded or saved, or when any operator loaded a behavior.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <behavior_core/behavior_tree.h>

namespace rviz_behavior_panel {

class UnsavedChanges {
 public:
  // The tree as it is now counts as saved.
  void markSaved(const behavior_core::BehaviorTree& tree);
  // File roots whose content changed since markSaved; recomputed only when the tree's revision moved.
  const std::vector<const behavior_core::NodeDefinition*>& update(const behavior_core::BehaviorTree& tree);
  bool any() const { return !dirty_.empty(); }

 private:
  std::map<std::string, std::string> saved_;  // file path -> subtree JSON
  std::uint64_t revision_ = ~std::uint64_t{0};
  const behavior_core::NodeDefinition* root_ = nullptr;
  std::vector<const behavior_core::NodeDefinition*> dirty_;
};

}  // namespace rviz_behavior_panel
