#pragma once
// Declarations the action types share, so every type spells a field the same way (names, units,
// ranges, mirror rules). The rviz panel draws markers from these names.

#include <string>
#include <vector>

#include <behavior_core/field.h>

namespace behavior_nodes_plugins {

// A side: "left" or "right", swapped by mirroring.
inline behavior_core::FieldSpec& declareSide(behavior_core::FieldSet& fields, std::string* side) {
  return fields.declare("side", side)
      .oneOf({"left", "right"})
      .mirrored(behavior_core::MirrorRule::SwapSides)
      .describe("Which side of the robot.");
}

// A tf2 frame name; names with Left/Right swap when mirrored.
inline behavior_core::FieldSpec& declareFrame(behavior_core::FieldSet& fields, const std::string& name,
                                              std::string* frame, const std::string& what) {
  return fields.declare(name, frame).as(behavior_core::FieldKind::FrameName).describe(what);
}

// x, y, z in the parent frame; y changes sign when mirrored across the parent's x-z plane.
inline void declarePosition(behavior_core::FieldSet& fields, double* x, double* y, double* z) {
  using behavior_core::Unit;
  fields.declare("x", x, Unit::Meters).optional().describe("Position in parentFrame.");
  fields.declare("y", y, Unit::Meters)
      .optional()
      .mirrored(behavior_core::MirrorRule::Negate)
      .describe("Position in parentFrame.");
  fields.declare("z", z, Unit::Meters).optional().describe("Position in parentFrame.");
}

inline behavior_core::FieldSpec& declareRoll(behavior_core::FieldSet& fields, double* roll_deg) {
  return fields.declare("rollDeg", roll_deg, behavior_core::Unit::Degrees)
      .optional()
      .range(-180.0, 180.0)
      .mirrored(behavior_core::MirrorRule::Negate)
      .describe("Rotation about parentFrame's x (applied first).");
}
inline behavior_core::FieldSpec& declarePitch(behavior_core::FieldSet& fields, double* pitch_deg) {
  return fields.declare("pitchDeg", pitch_deg, behavior_core::Unit::Degrees)
      .optional()
      .range(-180.0, 180.0)
      .describe("Rotation about parentFrame's y (after roll).");
}
inline behavior_core::FieldSpec& declareYaw(behavior_core::FieldSet& fields, double* yaw_deg) {
  return fields.declare("yawDeg", yaw_deg, behavior_core::Unit::Degrees)
      .optional()
      .range(-180.0, 180.0)
      .mirrored(behavior_core::MirrorRule::Negate)
      .describe("Rotation about parentFrame's z (applied last).");
}

// Joint goals in degrees, in the body part's joint order; mirrored through the robot's table group.
inline behavior_core::FieldSpec& declareJointAngles(behavior_core::FieldSet& fields, std::vector<double>* angles,
                                                    const std::string& group, const std::string& order) {
  return fields.declare("jointAnglesDeg", angles, behavior_core::Unit::Degrees)
      .optional()
      .range(-360.0, 360.0)
      .mirroredByTable(group)
      .describe("Joint goals in order " + order + ".");
}

inline behavior_core::FieldSpec& declareTrajectoryDuration(behavior_core::FieldSet& fields, double* duration) {
  return fields.declare("trajectoryDuration", duration, behavior_core::Unit::Seconds)
      .optional()
      .range(0.05, 120.0)
      .describe("Time to reach the goal.");
}

inline void declareTolerances(behavior_core::FieldSet& fields, double* position_tolerance,
                              double* orientation_tolerance_deg) {
  using behavior_core::Unit;
  if (position_tolerance)
    fields.declare("positionTolerance", position_tolerance, Unit::Meters)
        .optional()
        .range(0.001, 1.0)
        .describe("The controller fails the action when the control frame ends farther than this from the goal.");
  fields.declare("orientationToleranceDeg", orientation_tolerance_deg, Unit::Degrees)
      .optional()
      .range(0.1, 180.0)
      .describe("The controller fails the action when the control frame ends turned farther than this from the goal.");
}

inline behavior_core::FieldSpec& declareHoldPoseInWorld(behavior_core::FieldSet& fields, bool* hold) {
  return fields.declare("holdPoseInWorld", hold)
      .optional()
      .describe("After reaching the goal keep the control frame fixed in the world (else it moves with the pelvis).");
}

// The task-space goal the arm, leg and pelvis actions share: a pose in the type's parentFrame,
// reached in trajectoryDuration, checked against the tolerances, then held. A definition derives
// from it and calls declarePoseGoal where the fields belong in its declaration order.
struct PoseGoal {
  double x = 0.0, y = 0.0, z = 0.0;
  double rollDeg = 0.0, pitchDeg = 0.0, yawDeg = 0.0;
  double trajectoryDuration = 2.0;
  double positionTolerance = 0.03;
  double orientationToleranceDeg = 10.0;
  bool holdPoseInWorld = false;

  void declarePoseGoal(behavior_core::FieldSet& fields) {
    declarePosition(fields, &x, &y, &z);
    declareRoll(fields, &rollDeg);
    declarePitch(fields, &pitchDeg);
    declareYaw(fields, &yawDeg);
    declareTrajectoryDuration(fields, &trajectoryDuration);
    declareTolerances(fields, &positionTolerance, &orientationToleranceDeg);
    declareHoldPoseInWorld(fields, &holdPoseInWorld);
  }
};

// Modes of types that take a joint goal or a task-space goal.
constexpr const char* kJointspace = "jointspace";
constexpr const char* kTaskspace = "taskspace";
inline behavior_core::FieldSpec& declareSpaceMode(behavior_core::FieldSet& fields, std::string* mode) {
  return fields.declare("mode", mode)
      .oneOf({kJointspace, kTaskspace})
      .describe("jointspace: jointAnglesDeg (or a preset); taskspace: the pose fields relative to parentFrame.");
}

}  // namespace behavior_nodes_plugins
