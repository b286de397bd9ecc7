#pragma once
// CRDT metadata kept beside a tree: one record per root field, per declared field of every
// definition, per child list, and for the topology as a whole. Definitions carry a revision that
// counts every change, so a replica can tell from a compact entry that it holds stale data.

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "behavior_core/behavior_tree.h"
#include "behavior_core/sync/modification_record.h"
#include "behavior_core/sync/root_fields.h"

namespace behavior_core::sync {

struct DefinitionRecords {
  std::uint32_t id = 0;
  std::uint32_t revision = 0;
  std::vector<ModificationRecord> fields;  // declaration order
  ModificationRecord children;
};

class TreeSyncMetadata {
 public:
  // Records of a definition, created on first use (with a fresh id when assign_id).
  DefinitionRecords& of(const NodeDefinition& definition);
  DefinitionRecords* find(const NodeDefinition& definition);
  // Forgets definitions no longer in the tree.
  void prune(const BehaviorTree& tree);
  void clear();

  std::array<ModificationRecord, kRootFieldCount> root_fields{};
  ModificationRecord topology;

 private:
  std::unordered_map<const NodeDefinition*, DefinitionRecords> definitions_;
  std::uint32_t next_definition_id_ = 1;
};

}  // namespace behavior_core::sync
