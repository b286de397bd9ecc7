#pragma once
// One authored footstep of a WalkAction: where a sole lands, relative to the walk's parentFrame.

#include <string>

#include <behavior_core/field.h>

namespace behavior_nodes_plugins {

struct FootstepRow {
  std::string side = "left";
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double yawDeg = 0.0;

  void declareColumns(behavior_core::FieldSet& columns) {
    using behavior_core::MirrorRule;
    using behavior_core::Unit;
    columns.declare("side", &side).oneOf({"left", "right"}).mirrored(MirrorRule::SwapSides).describe("Which foot.");
    columns.declare("x", &x, Unit::Meters).describe("Sole position in parentFrame.");
    columns.declare("y", &y, Unit::Meters).mirrored(MirrorRule::Negate).describe("Sole position in parentFrame.");
    columns.declare("z", &z, Unit::Meters).optional().describe("Sole height in parentFrame.");
    columns.declare("yawDeg", &yawDeg, Unit::Degrees)
        .range(-180.0, 180.0)
        .mirrored(MirrorRule::Negate)
        .describe("Sole heading in parentFrame.");
  }
};

}  // namespace behavior_nodes_plugins
