#include "humanoid_wbc/controller_parameters.h"

#include <cmath>
#include <cstdio>

#include "humanoid_wbc/walking_parameter_checks.h"

namespace humanoid_wbc {

std::optional<JointGains> matchingGains(const std::vector<JointGains>& gains, const std::string& joint) {
  for (const JointGains& entry : gains)
    if (joint.find(entry.match) != std::string::npos) return entry;
  return std::nullopt;
}

JointGains gainsFor(const std::vector<JointGains>& gains, const std::string& joint) {
  return matchingGains(gains, joint).value_or(JointGains{});
}

std::string checkControllerParameters(const ControllerParameters& parameters) {
  const std::string walking = checkWalkingParameters(parameters.walking);
  if (!walking.empty()) return walking;
  const double planned = parameters.planned_step_length;
  if (!(planned > 0.0) || !std::isfinite(planned))
    return "walking parameter planned_step_length must be a positive number";
  if (planned > parameters.walking.max_step_length) {
    char reason[160];
    std::snprintf(reason, sizeof(reason),
                  "walking parameter planned_step_length (%.3f m) exceeds max_step_length (%.3f m)", planned,
                  parameters.walking.max_step_length);
    return reason;
  }
  if (!(parameters.leg_weight_shift_time >= 0.0) || !std::isfinite(parameters.leg_weight_shift_time))
    return "parameter leg_weight_shift_time must be a non-negative number";
  return "";
}

}  // namespace humanoid_wbc
