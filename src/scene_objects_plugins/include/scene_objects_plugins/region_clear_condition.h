#pragma once
// RegionClearCondition: a leaf that succeeds when a sphere, capsule or box posed in any frame (a
// doorway's, the pelvis') holds at most maxOccupiedVoxels occupied voxels of the scene's occupancy
// map (is the doorway free of people?). It succeeds or fails at once with the count and where one
// occupied voxel is, so it halts a sequence and works as a fallback's try. It asks the scene its
// executor was given (robot().scene); a map older than maxMapAge fails as stale.

#include <behavior_core/node_definition.h>
#include <behavior_core/node_executor.h>
#include <behavior_core/node_type.h>

#include "scene_objects_plugins/shape_fields.h"

namespace scene_objects_plugins {

class RegionClearConditionDefinition : public behavior_core::ConditionDefinition, public ShapeFields {
 public:
  RegionClearConditionDefinition();
  int maxOccupiedVoxels = 0;
  double maxMapAge = 1.0;  // s
};

class RegionClearConditionExecutor : public behavior_core::ConditionExecutor<RegionClearConditionDefinition> {
 public:
  using ConditionExecutor::ConditionExecutor;
  bool evaluate(behavior_core::ExecutionContext& context) override;
};

using RegionClearConditionType =
    behavior_core::NodeTypeOf<RegionClearConditionDefinition, RegionClearConditionExecutor>;

}  // namespace scene_objects_plugins
