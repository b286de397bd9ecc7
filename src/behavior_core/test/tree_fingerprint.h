#pragma once
// Everything replicas must agree on, as text: root fields, then every node's id, type, fields and
// child count in depth-first order.

#include <string>

#include <behavior_core/behavior_tree.h>
#include <behavior_core/definition_fields.h>

namespace behavior_core::test_support {

inline std::string fingerprint(const BehaviorTree& tree) {
  const RootControls& controls = tree.controls();
  std::string text = "auto=" + std::to_string(controls.automaticExecution) +
                     " next=" + std::to_string(controls.nextExecutionIndex) +
                     " concurrency=" + std::to_string(controls.concurrencyEnabled) + "\n";
  for (const NodeState* node : tree.nodes())
    text += std::to_string(node->id()) + " " + node->definition().typeName() + " " + fieldsToJson(node->definition()) +
            " children=" + std::to_string(node->children().size()) + "\n";
  return text;
}

}  // namespace behavior_core::test_support
