#include <optional>

#include <tf2_eigen/tf2_eigen.h>

#include "action_executors.h"
#include "command_building.h"

#include "behavior_nodes_plugins/footstep_resolution.h"
#include "behavior_nodes_plugins/turn_walk_turn_planner.h"

namespace behavior_nodes_plugins {

namespace {
constexpr const char* kLeftSole = "left_sole_frame";
constexpr const char* kRightSole = "right_sole_frame";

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

std::string sendAction(const WalkActionDefinition& walk, RobotContext& robot, const std::string& command_id,
                       CommandSent& sent) {
  RobotLink& link = robot.link;
  const std::optional<WalkingLimits> published = link.walkingLimits();
  if (!published) return missingLimits(link);
  const WalkingLimits& limits = *published;
  std::string error;
  Eigen::Isometry3d parent;
  if (!link.lookupPose(walk.parentFrame, parent, error)) return error;

  std::vector<WorldFootstep> steps;
  if (walk.mode == kWalkFootsteps) {
    steps = resolveFootsteps(parent, walk.footsteps);
  } else {
    Eigen::Isometry3d left, right;
    if (!link.lookupPose(kLeftSole, left, error) || !link.lookupPose(kRightSole, right, error)) return error;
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
  return {};
}

}  // namespace behavior_nodes_plugins
