#pragma once
// ShapeContainsCondition: a leaf that checks the camera's points inside a sphere, capsule or box
// posed in any frame (a scene object's, a hand's) against a count range and, optionally, a mean
// HSV range (paper: door ajar? a person in the doorway? which color is the ball in the hand?). It
// succeeds or fails at once, with the count and the mean color in its log and status, so it works
// in a sequence (halt on failure) and as a fallback's try. It counts through the scene its executor
// was given (robot().scene): the latest cloud, bounded to the pixels the shape covers.

#include <vector>

#include <behavior_core/node_definition.h>
#include <behavior_core/node_executor.h>
#include <behavior_core/node_type.h>

#include "scene_objects_plugins/shape_fields.h"

namespace scene_objects_plugins {

class ShapeContainsConditionDefinition : public behavior_core::ConditionDefinition, public ShapeFields {
 public:
  ShapeContainsConditionDefinition();
  int minPoints = 1;
  int maxPoints = -1;          // -1: no maximum
  std::vector<double> minHsv;  // [h, s, v] on OpenCV's scale; empty: no bound
  std::vector<double> maxHsv;
  double maxCloudAge = 0.5;  // s
};

class ShapeContainsConditionExecutor : public behavior_core::ConditionExecutor<ShapeContainsConditionDefinition> {
 public:
  using ConditionExecutor::ConditionExecutor;
  void update(behavior_core::ExecutionContext& context) override;
  bool evaluate(behavior_core::ExecutionContext& context) override;
};

using ShapeContainsConditionType =
    behavior_core::NodeTypeOf<ShapeContainsConditionDefinition, ShapeContainsConditionExecutor>;

}  // namespace scene_objects_plugins
