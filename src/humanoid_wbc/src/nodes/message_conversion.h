#pragma once
// behavior_msgs commands to the controller's core types; each returns why a message is invalid
// (empty when it converted).

#include <string>
#include <vector>

#include <behavior_msgs/BodyPartCommand.h>
#include <behavior_msgs/FootstepPlan.h>
#include <behavior_msgs/WalkingLimits.h>
#include <sensor_msgs/JointState.h>

#include "humanoid_wbc/controller_parameters.h"

#include "humanoid_wbc/part_executor.h"
#include "humanoid_wbc/walking_pattern_generator.h"
#include "humanoid_wbc/whole_body_controller.h"

namespace humanoid_wbc {

std::string fromMessage(const behavior_msgs::BodyPartCommand& msg, PartCommand* command);
// Footstep poses are resolved to the world when the plan arrives.
std::string fromMessage(const behavior_msgs::FootstepPlan& msg, const FrameResolver& resolver,
                        std::vector<PlannedFootstep>* steps);
// The controller's step limits and default timing, as it publishes them (/wbc/walking_limits).
behavior_msgs::WalkingLimits walkingLimits(const ControllerParameters& parameters);

// The time and joints of a measured state from /joint_states (its base pose comes from tf). Joint
// names are matched to the model once per message layout, in *state_to_model.
void measuredJoints(const sensor_msgs::JointState& state, const RobotModel& model, std::vector<int>* state_to_model,
                    MeasuredState* measured);

}  // namespace humanoid_wbc
