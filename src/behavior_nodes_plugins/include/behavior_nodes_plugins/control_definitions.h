#pragma once
// Control node types. The whole tree is one sequence, so these only organize leaves; the tree
// executor runs their semantics from controlSemantics().

#include <behavior_core/node_definition.h>

namespace behavior_nodes_plugins {

// Groups leaves into a subsequence.
class SequenceDefinition : public behavior_core::ControlDefinition {};

// One try (its first concurrent group) and one catch (the rest, run as a sequence, skipped when
// every try leaf succeeded, never started before every try leaf is done).
class FallbackDefinition : public behavior_core::ControlDefinition {
 public:
  behavior_core::ControlSemantics controlSemantics() const override {
    return behavior_core::ControlSemantics::TryCatch;
  }
};

}  // namespace behavior_nodes_plugins
