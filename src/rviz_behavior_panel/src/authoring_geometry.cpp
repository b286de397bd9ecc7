#include "rviz_behavior_panel/authoring_geometry.h"

#include <unordered_map>

#include <nlohmann/json.hpp>

#include "behavior_core/execute_after.h"

namespace rviz_behavior_panel {

using behavior_core::NodeDefinition;
using behavior_core::NodeId;
using behavior_core::NodeState;
using nlohmann::ordered_json;

namespace {

// The field's value as the file would hold it; null when the type does not declare it.
ordered_json value(const NodeDefinition& definition, const char* name) {
  ordered_json out;
  if (const auto* field = definition.fields().find(name)) field->write(out);
  return out;
}

bool number(const NodeDefinition& definition, const char* name, double& out) {
  ordered_json v = value(definition, name);
  if (!v.is_number()) return false;
  out = v.get<double>();
  return true;
}

std::string text(const NodeDefinition& definition, const char* name) {
  ordered_json v = value(definition, name);
  return v.is_string() ? v.get<std::string>() : std::string();
}

// x and y at least; the other pose fields a type leaves out count as 0.
std::optional<PoseGoal> readPose(const NodeDefinition& definition, const std::string& frame,
                                 std::array<bool, 6>& declared) {
  PoseGoal pose;
  pose.frame = frame;
  double* targets[] = {&pose.x, &pose.y, &pose.z, &pose.roll_deg, &pose.pitch_deg, &pose.yaw_deg};
  for (std::size_t i = 0; i < kPoseFieldNames.size(); ++i)
    declared[i] = number(definition, kPoseFieldNames[i], *targets[i]);
  if (!declared[0] || !declared[1]) {
    declared = {};
    return std::nullopt;
  }
  return pose;
}

std::vector<FootstepGoal> readFootsteps(const NodeDefinition& definition) {
  std::vector<FootstepGoal> steps;
  ordered_json list = value(definition, "footsteps");
  if (!list.is_array()) return steps;
  for (const auto& record : list) {
    if (!record.is_object()) continue;
    FootstepGoal step;
    std::string side = record.value("side", std::string("left"));
    step.left = side.empty() || (side[0] != 'r' && side[0] != 'R');
    step.x = record.value("x", 0.0);
    step.y = record.value("y", 0.0);
    step.z = record.value("z", 0.0);
    step.yaw_deg = record.value("yawDeg", 0.0);
    steps.push_back(step);
  }
  return steps;
}

std::optional<ScrewGoal> readScrew(const NodeDefinition& definition) {
  ordered_json axis = value(definition, "screwAxisPose");
  if (!axis.is_array() || axis.size() != 6) return std::nullopt;
  ScrewGoal screw;
  screw.frame = text(definition, "objectFrame");
  if (screw.frame.empty()) return std::nullopt;
  for (std::size_t i = 0; i < 6; ++i) {
    if (!axis[i].is_number()) return std::nullopt;
    screw.axis_pose[i] = axis[i].get<double>();
  }
  number(definition, "translation", screw.translation);
  number(definition, "rotationDeg", screw.rotation_deg);
  return screw;
}

std::optional<ShapeVolume> readShape(const NodeDefinition& definition) {
  const std::string kind = text(definition, "shape");
  if (kind != "sphere" && kind != "capsule") return std::nullopt;
  ShapeVolume shape;
  shape.capsule = kind == "capsule";
  if (!number(definition, "radius", shape.radius) || shape.radius <= 0) return std::nullopt;
  if (shape.capsule) number(definition, "length", shape.length);
  return shape;
}

}  // namespace

std::optional<NodeGeometry> readGeometry(const NodeState& node, const std::string& default_frame) {
  const NodeDefinition& definition = node.definition();
  // Cheap rejection first: the panel reads every node on every snapshot.
  const auto& fields = definition.fields();
  const bool has_parent = fields.find("parentFrame") != nullptr;
  const bool has_steps = fields.find("footsteps") != nullptr;
  const bool has_screw = fields.find("screwAxisPose") != nullptr;
  if (!has_parent && !has_steps && !has_screw) return std::nullopt;

  NodeGeometry geometry;
  geometry.id = node.id();
  std::string frame = has_parent ? text(definition, "parentFrame") : std::string();
  if (frame.empty()) frame = default_frame;
  // Types with modes say when their pose fields are unused.
  const std::string mode = text(definition, "mode");
  if (has_parent && mode != "jointspace" && mode != "footsteps")
    geometry.pose = readPose(definition, frame, geometry.pose_fields);
  if (has_parent && fields.find("shape") != nullptr) {
    geometry.shape = readShape(definition);
    if (geometry.shape && !geometry.pose) geometry.pose = PoseGoal{frame};  // at the frame's origin, not editable
  }
  if (has_steps) {
    geometry.footsteps = readFootsteps(definition);
    geometry.footstep_frame = frame;
    geometry.stance = geometry.pose.has_value();
  }
  if (has_screw) geometry.screw = readScrew(definition);
  if (geometry.empty()) return std::nullopt;  // a shape always comes with a pose
  geometry.side = text(definition, "side");
  geometry.label = node.isLeaf() ? std::to_string(node.leaf.index) + " " + definition.name : definition.name;
  if (node.leaf.hasFailed)
    geometry.status = GeometryStatus::Failed;
  else if (node.leaf.isExecuting)
    geometry.status = GeometryStatus::Executing;
  else if (node.leaf.isNextForExecution)
    geometry.status = GeometryStatus::Next;
  return geometry;
}

std::vector<NodeGeometry> readSceneGeometry(const behavior_core::BehaviorTree& tree, NodeId selected,
                                            const std::string& default_frame) {
  std::vector<NodeGeometry> scene;
  std::unordered_map<NodeId, std::size_t> position;
  for (const NodeState* node : tree.nodes()) {
    auto geometry = readGeometry(*node, default_frame);
    if (!geometry) continue;
    geometry->selected = node->id() == selected;
    position[node->id()] = scene.size();
    scene.push_back(std::move(*geometry));
  }
  // Execute-after links, only between nodes the scene shows.
  const auto& leaves = tree.leaves();
  for (auto& geometry : scene) {
    const NodeState* node = tree.find(geometry.id);
    if (node == nullptr || !node->isLeaf()) continue;
    const int index = node->leaf.index;
    if (index < 0 || index >= static_cast<int>(leaves.size())) continue;
    const behavior_core::ExecuteAfterTarget after = behavior_core::resolveExecuteAfter(
        node->definition().executeAfter, index,
        [&leaves](int j) -> const std::string& { return leaves[j]->definition().name; });
    if (!after.problem.empty()) continue;  // the leaf cannot execute; there is nothing to draw
    const NodeState* target = after.index >= 0 ? leaves[after.index] : nullptr;
    if (target && target != node && position.count(target->id())) {
      geometry.execute_after = target->id();
      geometry.execute_after_named = after.named;
    }
  }
  return scene;
}

}  // namespace rviz_behavior_panel
