#pragma once
// DoorRoute: the routing step of a door traversal (paper, "Door Traversal": it routes the flow of
// execution to the door behavior for the door the door frame object perceives). When it runs, it
// reads the DoorFrame's kind and hinge side and makes the first leaf of the matching node next
// (as a Goto does): rightPull, leftPull, rightPush or leftPush. Each door behavior ends with a Goto
// past the others, so a traversal is one DoorRoute and the behaviors it routes to, composed by file
// reference. It fails with the reason when the door frame is not ready or no behavior is given for
// the kind it sees. Placed again after the door opens, it routes on what the door frame sees then.

#include <behavior_core/node_definition.h>
#include <behavior_core/node_executor.h>
#include <behavior_core/node_type.h>

namespace scene_objects_plugins {

class DoorRouteDefinition : public behavior_core::FlowDefinition {
 public:
  DoorRouteDefinition();
  std::string doorFrame = "door_frame";  // a DoorFrame scene object
  std::string rightPull, leftPull, rightPush, leftPush;
};

class DoorRouteExecutor : public behavior_core::TypedExecutor<DoorRouteDefinition> {
 public:
  using TypedExecutor::TypedExecutor;
  void update(behavior_core::ExecutionContext& context) override;
  behavior_core::LeafResult start(behavior_core::ExecutionContext& context) override;
};

using DoorRouteType = behavior_core::NodeTypeOf<DoorRouteDefinition, DoorRouteExecutor>;

}  // namespace scene_objects_plugins
