#pragma once
// Reads the controller's parameters from the private namespace (humanoid_wbc.yaml and the
// walking file's `walking:` and `balance:` blocks).

#include <ros/node_handle.h>

#include "humanoid_wbc/controller_parameters.h"

namespace humanoid_wbc {

ControllerParameters loadControllerParameters(const ros::NodeHandle& pnh);

}  // namespace humanoid_wbc
