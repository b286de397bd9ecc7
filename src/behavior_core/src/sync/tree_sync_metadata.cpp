#include "behavior_core/sync/tree_sync_metadata.h"

#include <unordered_set>

namespace behavior_core::sync {

DefinitionRecords& TreeSyncMetadata::of(const NodeDefinition& definition) {
  auto [it, inserted] = definitions_.try_emplace(&definition);
  if (inserted) {
    it->second.id = next_definition_id_++;
    it->second.fields.resize(definition.fields().all().size());
  }
  return it->second;
}

DefinitionRecords* TreeSyncMetadata::find(const NodeDefinition& definition) {
  auto it = definitions_.find(&definition);
  return it == definitions_.end() ? nullptr : &it->second;
}

void TreeSyncMetadata::prune(const BehaviorTree& tree) {
  std::unordered_set<const NodeDefinition*> alive;
  for (NodeState* node : tree.nodes()) alive.insert(&node->definition());
  for (auto it = definitions_.begin(); it != definitions_.end();)
    it = alive.count(it->first) ? std::next(it) : definitions_.erase(it);
}

void TreeSyncMetadata::clear() {
  definitions_.clear();
  root_fields = {};
  topology = {};
}

}  // namespace behavior_core::sync
