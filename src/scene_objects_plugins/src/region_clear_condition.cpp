#include "scene_objects_plugins/region_clear_condition.h"

#include <cstdio>

#include <behavior_core/behavior_scene.h>

namespace scene_objects_plugins {

using behavior_core::ExecutionContext;
using behavior_core::LogLevel;
using behavior_core::Unit;

RegionClearConditionDefinition::RegionClearConditionDefinition() {
  shape = "box";
  declareShapeFields(fields(), *this);
  fields()
      .declare("maxOccupiedVoxels", &maxOccupiedVoxels)
      .range(0, 100000000)
      .optional()
      .describe("Occupied voxels the region may hold and still count as clear.");
  fields()
      .declare("maxMapAge", &maxMapAge, Unit::Seconds)
      .range(0.0, 60.0)
      .optional()
      .describe("An occupancy map whose newest cloud is older fails the check as stale.");
}

bool RegionClearConditionExecutor::evaluate(ExecutionContext& context) {
  const auto& d = definition();
  behavior_core::OccupancyQueryResult result;
  const std::string error = robot().scene.countOccupiedInShape(shapeQuery(d, d.maxMapAge), context.now(), result);
  if (!error.empty()) {
    log(context, LogLevel::Error, error);
    return false;
  }
  char text[200];
  const bool clear = result.occupied <= std::size_t(d.maxOccupiedVoxels);
  if (result.occupied == 0) {
    std::snprintf(text, sizeof(text), "the %s is clear: no occupied voxel", d.shape.c_str());
  } else {
    std::snprintf(text, sizeof(text), "%zu occupied voxels in the %s (at most %d), one at (%.2f, %.2f, %.2f) in world",
                  result.occupied, d.shape.c_str(), d.maxOccupiedVoxels, result.first_x, result.first_y,
                  result.first_z);
  }
  log(context, clear ? LogLevel::Info : LogLevel::Warn, text);
  return clear;
}

}  // namespace scene_objects_plugins
