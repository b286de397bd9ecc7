#pragma once

#include <string>

#include <behavior_core/node_definition.h>

namespace behavior_nodes_plugins {

// When executed, makes the first leaf of the node named `target` next for execution.
class GotoDefinition : public behavior_core::FlowDefinition {
 public:
  GotoDefinition() {
    fields().declare("target", &target).as(behavior_core::FieldKind::NodeReference).describe("Node to go to next.");
  }
  std::string target;
};

}  // namespace behavior_nodes_plugins
