#pragma once
// Sanity of the walking parameters (e.g. as loaded from YAML), before any walking uses them.

#include <string>

#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

// Empty when usable, otherwise which parameter is wrong and why.
std::string checkWalkingParameters(const WalkingParameters& parameters);

}  // namespace humanoid_wbc
