#pragma once

#include <behavior_core/node_definition.h>

namespace behavior_nodes_plugins {

// Waits for `duration` seconds, then succeeds.
class WaitDefinition : public behavior_core::ActionDefinition {
 public:
  WaitDefinition() {
    fields().declare("duration", &duration, behavior_core::Unit::Seconds).min(0.0).describe("How long to wait.");
  }
  double duration = 1.0;
};

}  // namespace behavior_nodes_plugins
