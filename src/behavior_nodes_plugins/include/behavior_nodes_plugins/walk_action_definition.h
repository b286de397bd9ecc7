#pragma once

#include <string>
#include <vector>

#include <behavior_core/node_definition.h>
#include <behavior_core/record_list_field.h>

#include "behavior_nodes_plugins/action_fields.h"
#include "behavior_nodes_plugins/footstep_row.h"

namespace behavior_nodes_plugins {

constexpr const char* kWalkToGoal = "goal";
constexpr const char* kWalkFootsteps = "footsteps";

// Walks to a goal stance (turn toward it, walk straight, turn to its heading, feet squared) or
// along authored footsteps; both relative to parentFrame, resolved when the walk starts.
class WalkActionDefinition : public behavior_core::ActionDefinition {
 public:
  WalkActionDefinition() {
    using behavior_core::MirrorRule;
    using behavior_core::Unit;
    declareFrame(fields(), "parentFrame", &parentFrame, "Frame the goal stance or the footsteps are relative to.");
    fields()
        .declare("mode", &mode)
        .oneOf({kWalkToGoal, kWalkFootsteps})
        .describe("goal: plan steps to the stance x, y, yawDeg; footsteps: take the authored footsteps.");
    fields().declare("x", &x, Unit::Meters).optional().describe("Goal stance (between the feet) in parentFrame.");
    fields()
        .declare("y", &y, Unit::Meters)
        .optional()
        .mirrored(MirrorRule::Negate)
        .describe("Goal stance (between the feet) in parentFrame.");
    declareYaw(fields(), &yawDeg).describe("Goal stance heading in parentFrame.");
    fields().declare("footsteps", &footsteps).optional().describe("Authored steps, in order (footsteps mode).");
    fields()
        .declare("swingDuration", &swingDuration, Unit::Seconds)
        .optional()
        .range(0.0, 10.0)
        .describe("Swing time of each step; 0 = the robot's /wbc/walking/default_swing_duration.");
    fields()
        .declare("transferDuration", &transferDuration, Unit::Seconds)
        .optional()
        .range(0.0, 10.0)
        .describe("Double-support time before each step; 0 = the robot's /wbc/walking/default_transfer_duration.");
    fields()
        .declare("avoidOccupied", &avoidOccupied)
        .optional()
        .describe("Refuse a plan whose swing volumes hold occupied voxels of the scene's occupancy map.");
  }

  // Dry runs: the steps (authored, or planned from a stance at parentFrame's origin) times the
  // step time, with the default walking limits.
  double nominalDuration() const override;

  std::string parentFrame = "world";
  std::string mode = kWalkToGoal;
  double x = 0.0;
  double y = 0.0;
  double yawDeg = 0.0;
  std::vector<FootstepRow> footsteps;
  double swingDuration = 0.0;
  double transferDuration = 0.0;
  bool avoidOccupied = true;
};

}  // namespace behavior_nodes_plugins
