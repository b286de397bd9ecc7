#pragma once
// The one loader of a robot's mirror table, config/robots/<robot>_mirror.yaml:
//   joint_groups: {arm: [1, -1, ...], leg: [...]}
// used by behavior_tool mirror, the behavior executor (~mirror_table_file) and, through the
// executor's RobotContext, the action executors that mirror joint presets.

#include <string>

#include "behavior_core/mirror.h"

namespace behavior_core {

// Reads path into table; false with an error naming the file and the problem (missing file, YAML
// syntax with its line, a group that is not a list of numbers), table then unchanged.
bool loadMirrorTableFile(const std::string& path, MirrorTable& table, std::string& error);

}  // namespace behavior_core
