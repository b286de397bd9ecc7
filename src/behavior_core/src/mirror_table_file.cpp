#include "behavior_core/mirror_table_file.h"

#include <yaml-cpp/yaml.h>

namespace behavior_core {

bool loadMirrorTableFile(const std::string& path, MirrorTable& table, std::string& error) {
  try {
    const YAML::Node groups = YAML::LoadFile(path)["joint_groups"];
    if (!groups || !groups.IsMap()) {
      error = path + ": expected a map 'joint_groups' of group names to lists of signs";
      return false;
    }
    MirrorTable loaded;
    for (const auto& group : groups) {
      const std::string name = group.first.as<std::string>();
      if (!group.second.IsSequence()) {
        error = path + ": joint_groups/" + name + " must be a list of signs";
        return false;
      }
      loaded.joint_signs[name] = group.second.as<std::vector<double>>();
    }
    table = std::move(loaded);
    return true;
  } catch (const YAML::Exception& exception) {
    error = path + ": " + exception.what();
    return false;
  }
}

}  // namespace behavior_core
