#pragma once
// What the 3D scene shows of a node, read from its declared fields by name, so any node type that
// uses these names gets markers without panel changes:
//   parentFrame + x, y [, z, rollDeg, pitchDeg, yawDeg]    a pose goal (a hand, a body part); the
//                                                          missing ones count as 0 and the gizmo
//                                                          leaves them alone. Not while `mode` is
//                                                          "jointspace" or "footsteps".
//   footsteps + a pose goal (a walk's goal mode)           the goal stance: two translucent soles
//   footsteps: [{side, x, y, z, yawDeg}] in parentFrame    a walk's steps
//   objectFrame + screwAxisPose [x, y, z, rollDeg, pitchDeg, yawDeg] (x is the axis),
//   translation (m), rotationDeg                           a screw motion
//   shape ("sphere" | "capsule") + radius (m) [+ length (m)] at the pose goal (or the origin of
//   parentFrame); a capsule's axis is the pose's z          a shape volume (shape-contains conditions)
// Pure C++ over behavior_core's tree: no ROS, no Qt.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <behavior_core/behavior_tree.h>

namespace rviz_behavior_panel {

// Angles in degrees and lengths in meters, as the fields hold them.
struct PoseGoal {
  std::string frame;
  double x = 0, y = 0, z = 0, roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
  bool operator==(const PoseGoal& o) const {
    return frame == o.frame && x == o.x && y == o.y && z == o.z && roll_deg == o.roll_deg && pitch_deg == o.pitch_deg &&
           yaw_deg == o.yaw_deg;
  }
};

struct FootstepGoal {
  bool left = true;
  double x = 0, y = 0, z = 0, yaw_deg = 0;
  bool operator==(const FootstepGoal& o) const {
    return left == o.left && x == o.x && y == o.y && z == o.z && yaw_deg == o.yaw_deg;
  }
};

struct ScrewGoal {
  std::string frame;
  std::array<double, 6> axis_pose{};  // x, y, z, rollDeg, pitchDeg, yawDeg in frame; its x is the axis
  double translation = 0, rotation_deg = 0;
  bool operator==(const ScrewGoal& o) const {
    return frame == o.frame && axis_pose == o.axis_pose && translation == o.translation &&
           rotation_deg == o.rotation_deg;
  }
};

struct ShapeVolume {
  bool capsule = false;
  double radius = 0, length = 0;  // length: the capsule's cylinder, between the two half spheres
  bool operator==(const ShapeVolume& o) const {
    return capsule == o.capsule && radius == o.radius && length == o.length;
  }
};

enum class GeometryStatus { Idle, Next, Executing, Failed };

struct NodeGeometry {
  behavior_core::NodeId id = 0;
  std::string label;  // "3 Reach handle": leaf index and name
  std::string side;   // the node's `side` field when it has one ("left", "right")
  std::optional<PoseGoal> pose;
  std::array<bool, 6> pose_fields{};  // which of x..yawDeg the node declares (none: a frame's origin)
  bool stance = false;                // the pose is a walk's goal stance
  std::string footstep_frame;
  std::vector<FootstepGoal> footsteps;
  std::optional<ScrewGoal> screw;
  std::optional<ShapeVolume> shape;         // placed at `pose`
  behavior_core::NodeId execute_after = 0;  // the leaf this one waits for, when that leaf has geometry
  bool execute_after_named = false;         // named in executeAfter (not just the previous leaf)
  GeometryStatus status = GeometryStatus::Idle;
  bool selected = false;

  bool empty() const { return !pose && footsteps.empty() && !screw; }
  bool operator==(const NodeGeometry& o) const {
    return id == o.id && label == o.label && side == o.side && pose == o.pose && pose_fields == o.pose_fields &&
           stance == o.stance && footstep_frame == o.footstep_frame && footsteps == o.footsteps && screw == o.screw &&
           shape == o.shape && execute_after == o.execute_after && execute_after_named == o.execute_after_named &&
           status == o.status && selected == o.selected;
  }
};

// The node's geometry, or nullopt when none of its fields are scene fields (or they do not parse).
// default_frame stands in for a missing parentFrame.
std::optional<NodeGeometry> readGeometry(const behavior_core::NodeState& node, const std::string& default_frame);

// Every node with geometry, depth-first, with status, selection and execute-after links filled in.
std::vector<NodeGeometry> readSceneGeometry(const behavior_core::BehaviorTree& tree, behavior_core::NodeId selected,
                                            const std::string& default_frame);

// The pose goal's frame and values as the fields name them, for the gizmo's writes.
constexpr std::array<const char*, 6> kPoseFieldNames{"x", "y", "z", "rollDeg", "pitchDeg", "yawDeg"};

}  // namespace rviz_behavior_panel
