#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <tf2_eigen/tf2_eigen.h>

#include <behavior_core/behavior_scene.h>

#include "action_executors.h"
#include "command_building.h"

#include "behavior_nodes_plugins/footstep_resolution.h"
#include "behavior_nodes_plugins/turn_walk_turn_planner.h"

namespace behavior_nodes_plugins {

namespace {
constexpr const char* kLeftSole = "left_sole_frame";
constexpr const char* kRightSole = "right_sole_frame";

// Where a swing foot passes: from a little past its lift-off (its own shank stands there) to a
// little past where it lands, a foot wide, from above the floor's voxels to the swinging knee.
constexpr double kSwingPastStart = 0.15, kSwingPastEnd = 0.12, kSwingWidth = 0.12;  // m
constexpr double kSwingBottom = 0.10, kSwingTop = 0.50;                             // m above the soles
constexpr double kMaxMapAge = 1.0;                                                  // s

std::vector<behavior_core::ShapeQuery> swingVolumes(Eigen::Isometry3d left, Eigen::Isometry3d right,
                                                    const std::vector<WorldFootstep>& steps) {
  std::vector<behavior_core::ShapeQuery> volumes;
  for (const WorldFootstep& step : steps) {
    Eigen::Isometry3d& from = step.side == FootSide::Left ? left : right;
    const Eigen::Vector3d start = from.translation(), end = step.sole_in_world.translation();
    Eigen::Vector3d along = end - start;
    along.z() = 0.0;
    const double distance = along.norm();
    // A short step (a turn in place, a side step) is checked where it lands.
    const Eigen::Vector3d heading = distance > kSwingPastStart ? Eigen::Vector3d(along / distance)
                                                               : Eigen::Vector3d(step.sole_in_world.linear().col(0));
    const Eigen::Vector3d low = distance > kSwingPastStart ? Eigen::Vector3d(start + kSwingPastStart * heading)
                                                           : Eigen::Vector3d(end - kSwingPastEnd * heading);
    const Eigen::Vector3d high = end + kSwingPastEnd * heading;
    behavior_core::ShapeQuery volume;
    volume.shape = "box";
    volume.frame = behavior_core::kWorldFrame;
    volume.x = 0.5 * (low.x() + high.x()), volume.y = 0.5 * (low.y() + high.y());
    volume.z = std::max(start.z(), end.z()) + 0.5 * (kSwingBottom + kSwingTop);
    volume.yaw_deg = std::atan2(heading.y(), heading.x()) * 180.0 / M_PI;
    volume.size_x = (high - low).head<2>().norm(), volume.size_y = kSwingWidth,
    volume.size_z = kSwingTop - kSwingBottom;
    volume.max_age = kMaxMapAge;
    volumes.push_back(volume);
    from = step.sole_in_world;
  }
  return volumes;
}

// Why the plan's swings may not go (occupied voxels in one), or "". When the scene cannot tell (no
// occupancy map, a stale one), unchecked says why and the plan goes unchecked, as before maps.
std::string occupiedSwing(const std::vector<behavior_core::ShapeQuery>& volumes,
                          const std::vector<WorldFootstep>& steps, const behavior_core::BehaviorScene& scene,
                          double now, std::string& unchecked) {
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    behavior_core::OccupancyQueryResult occupied;
    const std::string error = scene.countOccupiedInShape(volumes[i], now, occupied);
    if (!error.empty()) {
      unchecked = error;
      return {};
    }
    if (occupied.occupied == 0) continue;
    char text[200];
    std::snprintf(
        text, sizeof(text),
        "step %zu of %zu (%s foot) would swing through %zu occupied voxels, one at (%.2f, %.2f, %.2f) in world", i + 1,
        steps.size(), steps[i].side == FootSide::Left ? "left" : "right", occupied.occupied, occupied.first_x,
        occupied.first_y, occupied.first_z);
    return text;
  }
  return {};
}

std::string missingLimits(const RobotLink& link) {
  return link.walkingLimits() ? std::string()
                              : std::string("the controller has not published its walking limits on ") +
                                    behavior_core::kWalkingLimitsTopic;
}
}  // namespace

std::string actionBlocker(const WalkActionDefinition& walk, const RobotContext& robot) {
  const RobotLink& link = robot.link;
  if (walk.mode == kWalkFootsteps)
    return firstReason({missingLimits(link), missingFrame(link, walk.parentFrame),
                        walk.footsteps.empty() ? "no footsteps authored (footsteps mode)" : ""});
  return firstReason({missingLimits(link), missingFrame(link, walk.parentFrame), missingFrame(link, kLeftSole),
                      missingFrame(link, kRightSole)});
}

std::string sendAction(const WalkActionDefinition& walk, RobotContext& robot, const std::string& command_id, double now,
                       CommandSent& sent) {
  RobotLink& link = robot.link;
  const std::optional<WalkingLimits> published = link.walkingLimits();
  if (!published) return missingLimits(link);
  const WalkingLimits& limits = *published;
  std::string error;
  Eigen::Isometry3d parent;
  if (!link.lookupPose(walk.parentFrame, parent, error)) return error;

  std::vector<WorldFootstep> steps;
  Eigen::Isometry3d left, right;
  const bool soles = link.lookupPose(kLeftSole, left, error) && link.lookupPose(kRightSole, right, error);
  if (walk.mode == kWalkFootsteps) {
    steps = resolveFootsteps(parent, walk.footsteps);
  } else {
    if (!soles) return error;
    const double ground = (left.translation().z() + right.translation().z()) / 2.0;
    const GroundPose goal = resolveGoalStance(parent, walk.x, walk.y, walk.yawDeg);
    for (const PlannedStep& step : planTurnWalkTurn(groundPoseOf(left), groundPoseOf(right), goal, limits))
      steps.push_back({step.side, groundPoseToWorld(step.sole, ground)});
    if (steps.empty()) {
      sent.nothing_to_do = true;
      sent.summary = "already standing at the goal stance: no steps";
      return {};
    }
  }

  std::string unchecked = soles ? "" : "the soles' frames: " + error;
  if (walk.avoidOccupied && soles) {
    const std::string blocked = occupiedSwing(swingVolumes(left, right, steps), steps, robot.scene, now, unchecked);
    if (!blocked.empty()) return blocked;
  }

  behavior_msgs::FootstepPlan plan;
  plan.command_id = command_id;
  plan.queue_mode = behavior_msgs::FootstepPlan::OVERRIDE;
  for (const WorldFootstep& step : steps) {
    behavior_msgs::Footstep footstep;
    footstep.side = step.side == FootSide::Left ? behavior_msgs::Footstep::LEFT : behavior_msgs::Footstep::RIGHT;
    footstep.sole_pose.header.frame_id = behavior_core::kWorldFrame;
    footstep.sole_pose.pose = tf2::toMsg(step.sole_in_world);
    footstep.swing_duration = walk.swingDuration;        // 0: the controller's default
    footstep.transfer_duration = walk.transferDuration;  // 0: the controller's default
    plan.footsteps.push_back(footstep);
  }
  link.send(plan);
  // The steps' time; the controller's status says when it expects to end, corrections included.
  sent.nominal_duration = walkNominalDuration(steps.size(), walk.swingDuration, walk.transferDuration, limits);
  sent.summary = "walking " + std::to_string(steps.size()) + " steps (" + walk.mode + " in '" + walk.parentFrame + "')";
  if (walk.avoidOccupied) sent.summary += unchecked.empty() ? ", swings clear" : ", swings unchecked: " + unchecked;
  return {};
}

}  // namespace behavior_nodes_plugins
