#include "behavior_core/node_definition.h"

namespace behavior_core {

const char* toString(NodeRole role) {
  switch (role) {
    case NodeRole::Control: return "control";
    case NodeRole::Action: return "action";
    case NodeRole::Condition: return "condition";
    case NodeRole::Flow: return "flow";
  }
  return "unknown";
}

NodeDefinition::NodeDefinition() {
  fields_.declare("name", &name).describe("Shown to the operator; goto and executeAfter refer to it.");
  fields_.declare("notes", &notes).optional().omitWhenEmpty().describe("Free text for the operator.");
}

LeafDefinition::LeafDefinition() {
  fields()
      .declare("executeAfter", &executeAfter)
      .as(FieldKind::NodeReference)
      .optional()
      .describe("Leaf this one waits for: Previous, Beginning, or an earlier leaf's name.");
}

double NodeDefinition::nominalDuration() const {
  for (const char* key : {"duration", "trajectoryDuration"}) {
    if (const auto* bound = dynamic_cast<const BoundField<double>*>(fields_.find(key))) return bound->value();
  }
  return 1.0;
}

}  // namespace behavior_core
