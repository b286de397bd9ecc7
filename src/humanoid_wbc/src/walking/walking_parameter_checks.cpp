#include "humanoid_wbc/walking_parameter_checks.h"

#include <cmath>
#include <utility>

namespace humanoid_wbc {

std::string checkWalkingParameters(const WalkingParameters& parameters) {
  const std::pair<const char*, double> positive[] = {
      {"com_height", parameters.com_height},
      {"gravity", parameters.gravity},
      {"default_swing_duration", parameters.default_swing_duration},
      {"default_transfer_duration", parameters.default_transfer_duration},
      {"default_swing_height", parameters.default_swing_height},
      {"initial_transfer_duration", parameters.initial_transfer_duration},
      {"final_transfer_duration", parameters.final_transfer_duration},
      {"nominal_step_width", parameters.nominal_step_width},
      {"max_step_length", parameters.max_step_length},
      {"max_step_width", parameters.max_step_width},
      {"min_step_width", parameters.min_step_width},
      {"max_step_yaw_deg", parameters.max_step_yaw_deg},
      {"max_step_height", parameters.max_step_height}};
  for (const auto& [name, value] : positive)
    if (!(value > 0.0) || !std::isfinite(value))
      return std::string("walking parameter ") + name + " must be a positive number";
  if (!(parameters.preview_horizon >= 0.5) || !std::isfinite(parameters.preview_horizon))
    return "walking parameter preview_horizon must be at least 0.5 s (about 1.6 s is usual)";
  if (parameters.min_step_width > parameters.max_step_width)
    return "walking parameter min_step_width exceeds max_step_width";
  return "";
}

}  // namespace humanoid_wbc
