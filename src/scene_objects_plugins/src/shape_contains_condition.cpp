#include "scene_objects_plugins/shape_contains_condition.h"

#include <cstdio>

#include <behavior_core/behavior_scene.h>

namespace scene_objects_plugins {

using behavior_core::ExecutionContext;
using behavior_core::LogLevel;
using behavior_core::Unit;

ShapeContainsConditionDefinition::ShapeContainsConditionDefinition() {
  declareShapeFields(fields(), *this);
  fields().declare("minPoints", &minPoints).range(0, 100000000).optional().describe("Points inside, at least.");
  fields()
      .declare("maxPoints", &maxPoints)
      .range(-1, 100000000)
      .optional()
      .describe("Points inside, at most (-1: no maximum).");
  fields().declare("minHsv", &minHsv).optional().describe("Mean color at least [h 0-179, s, v 0-255]; [] none.");
  fields().declare("maxHsv", &maxHsv).optional().describe("Mean color at most [h, s, v]; [] none.");
  fields()
      .declare("maxCloudAge", &maxCloudAge, Unit::Seconds)
      .range(0.0, 60.0)
      .optional()
      .describe("An older camera cloud fails the check as stale.");
}

void ShapeContainsConditionExecutor::update(ExecutionContext&) {
  const auto& d = definition();
  auto bad = [](const std::vector<double>& hsv) { return !hsv.empty() && hsv.size() != 3; };
  if (bad(d.minHsv) || bad(d.maxHsv)) {
    state().setCanExecute(false, "minHsv and maxHsv are [h, s, v] or []");
    return;
  }
  if (d.maxPoints >= 0 && d.maxPoints < d.minPoints) {
    state().setCanExecute(false, "maxPoints is below minPoints");
    return;
  }
  state().setCanExecute(true);
}

bool ShapeContainsConditionExecutor::evaluate(ExecutionContext& context) {
  const auto& d = definition();
  const behavior_core::ShapeQuery query = shapeQuery(d, d.maxCloudAge);
  behavior_core::ShapeQueryResult result;
  const std::string error = robot().scene.countPointsInShape(query, context.now(), result);
  if (!error.empty()) {
    log(context, LogLevel::Error, error);
    return false;
  }
  char text[200];
  std::snprintf(text, sizeof(text), "%zu points in the %s (wanted %d to %s)", result.points, d.shape.c_str(),
                d.minPoints, d.maxPoints < 0 ? "any" : std::to_string(d.maxPoints).c_str());
  std::string report = text;
  if (result.has_color) {
    std::snprintf(text, sizeof(text), ", mean HSV (%.0f, %.0f, %.0f)", result.hue, result.saturation, result.value);
    report += text;
  }
  bool pass =
      result.points >= std::size_t(d.minPoints) && (d.maxPoints < 0 || result.points <= std::size_t(d.maxPoints));
  if (pass && (!d.minHsv.empty() || !d.maxHsv.empty())) {
    const double hsv[3] = {result.hue, result.saturation, result.value};
    if (!result.has_color) {
      pass = false;
      report += ", no color to check";
    }
    for (int i = 0; i < 3 && pass; ++i) {
      if ((!d.minHsv.empty() && hsv[i] < d.minHsv[i]) || (!d.maxHsv.empty() && hsv[i] > d.maxHsv[i])) {
        pass = false;
        report += ", mean color outside the HSV range";
      }
    }
  }
  log(context, pass ? LogLevel::Info : LogLevel::Warn, report);
  return pass;
}

}  // namespace scene_objects_plugins
