#pragma once

#include <behavior_core/node_definition.h>

namespace behavior_nodes_plugins {

// A named no-op: a place to go to, or to wait for, with a name that means something to the operator.
class CheckpointDefinition : public behavior_core::FlowDefinition {};

}  // namespace behavior_nodes_plugins
