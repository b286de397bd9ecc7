#include "rviz_behavior_panel/gizmo_pose.h"

#include <cmath>

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

#include <nlohmann/json.hpp>

#include <behavior_core/field.h>

namespace rviz_behavior_panel {

namespace {
constexpr double kDegrees = M_PI / 180.0;

double* member(PoseGoal& goal, const std::string& field) {
  double* members[] = {&goal.x, &goal.y, &goal.z, &goal.roll_deg, &goal.pitch_deg, &goal.yaw_deg};
  for (std::size_t i = 0; i < kPoseFieldNames.size(); ++i)
    if (field == kPoseFieldNames[i]) return members[i];
  return nullptr;
}
tf2::Quaternion rotationOf(const PoseGoal& goal) {
  tf2::Quaternion q;
  q.setRPY(goal.roll_deg * kDegrees, goal.pitch_deg * kDegrees, goal.yaw_deg * kDegrees);
  return q;
}
}  // namespace

geometry_msgs::Pose toPoseMessage(const PoseGoal& goal) {
  geometry_msgs::Pose pose;
  pose.position.x = goal.x;
  pose.position.y = goal.y;
  pose.position.z = goal.z;
  tf2::Quaternion q = rotationOf(goal);
  pose.orientation.x = q.x();
  pose.orientation.y = q.y();
  pose.orientation.z = q.z();
  pose.orientation.w = q.w();
  return pose;
}

std::vector<std::pair<std::string, double>> changedPoseFields(const PoseGoal& goal,
                                                              const geometry_msgs::Pose& dragged) {
  using behavior_core::roundForFile;
  using behavior_core::Unit;
  std::vector<std::pair<std::string, double>> changed;
  const double position[] = {dragged.position.x, dragged.position.y, dragged.position.z};
  const double current[] = {goal.x, goal.y, goal.z};
  for (int i = 0; i < 3; ++i) {
    double value = roundForFile(position[i], Unit::Meters);
    if (value != roundForFile(current[i], Unit::Meters)) changed.emplace_back(kPoseFieldNames[i], value);
  }
  tf2::Quaternion rotation(dragged.orientation.x, dragged.orientation.y, dragged.orientation.z, dragged.orientation.w);
  if (rotation.length2() < 1e-12) return changed;  // no orientation in the feedback: position only
  rotation.normalize();
  // The same rotation has two roll-pitch-yaw triples: compare rotations, not numbers.
  if (rotation.angleShortestPath(rotationOf(goal)) < 0.5 * 0.01 * kDegrees) return changed;
  double angles[3];
  tf2::Matrix3x3(rotation).getRPY(angles[0], angles[1], angles[2]);
  const double current_deg[] = {goal.roll_deg, goal.pitch_deg, goal.yaw_deg};
  for (int i = 0; i < 3; ++i) {
    double value = roundForFile(angles[i] / kDegrees, Unit::Degrees);
    if (value != roundForFile(current_deg[i], Unit::Degrees)) changed.emplace_back(kPoseFieldNames[3 + i], value);
  }
  return changed;
}

PoseGoal withFields(PoseGoal goal, const std::vector<std::pair<std::string, double>>& fields) {
  for (const auto& [field, value] : fields)
    if (double* target = member(goal, field)) *target = value;
  return goal;
}

geometry_msgs::Pose toPoseMessage(const FootstepGoal& step) {
  return toPoseMessage(PoseGoal{"", step.x, step.y, step.z, 0, 0, step.yaw_deg});
}

std::optional<std::string> movedFootstepsJson(const std::vector<FootstepGoal>& steps, std::size_t index,
                                              const geometry_msgs::Pose& dragged) {
  using behavior_core::roundForFile;
  using behavior_core::Unit;
  if (index >= steps.size()) return std::nullopt;
  std::vector<FootstepGoal> moved = steps;
  FootstepGoal& step = moved[index];
  step.x = roundForFile(dragged.position.x, Unit::Meters);
  step.y = roundForFile(dragged.position.y, Unit::Meters);
  tf2::Quaternion rotation(dragged.orientation.x, dragged.orientation.y, dragged.orientation.z, dragged.orientation.w);
  if (rotation.length2() > 1e-12) {
    double roll, pitch, yaw;
    tf2::Matrix3x3(rotation.normalized()).getRPY(roll, pitch, yaw);
    step.yaw_deg = roundForFile(yaw / kDegrees, Unit::Degrees);
  }
  const FootstepGoal& before = steps[index];
  if (step.x == roundForFile(before.x, Unit::Meters) && step.y == roundForFile(before.y, Unit::Meters) &&
      step.yaw_deg == roundForFile(before.yaw_deg, Unit::Degrees))
    return std::nullopt;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& s : moved)
    list.push_back({{"side", s.left ? "left" : "right"}, {"x", s.x}, {"y", s.y}, {"z", s.z}, {"yawDeg", s.yaw_deg}});
  return list.dump();
}

}  // namespace rviz_behavior_panel
