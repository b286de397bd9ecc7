#include "bullet_sim/robot_config.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bullet_sim {
JointTarget RobotConfig::holdTarget(const std::string& joint) const {
  JointTarget target;
  auto home = home_pose.find(joint);
  target.position = home == home_pose.end() ? 0.0 : home->second;
  for (const auto& gain : hold_gains)
    if (joint.find(gain.match) != std::string::npos) {
      target.kp = gain.kp;
      target.kd = gain.kd;
      break;
    }
  return target;
}

RobotConfig loadRobotConfig(const std::string& yaml_path) {
  try {
    const YAML::Node root = YAML::LoadFile(yaml_path);
    RobotConfig config;
    const std::string dir = yaml_path.substr(0, yaml_path.find_last_of('/') + 1);
    const std::string urdf = root["urdf"].as<std::string>();
    config.urdf_path = urdf.front() == '/' ? urdf : dir + urdf;
    std::ifstream file(config.urdf_path);
    if (!file) throw std::runtime_error("cannot read " + config.urdf_path);
    std::stringstream text;
    text << file.rdbuf();
    config.urdf_xml = text.str();
    if (root["base_link"]) config.base_link = root["base_link"].as<std::string>();
    for (const auto& entry : root["home_pose"])
      config.home_pose[entry.first.as<std::string>()] = entry.second.as<double>();
    if (root["sole_frames"]) config.sole_frames = root["sole_frames"].as<std::vector<std::string>>();
    for (const auto& gain : root["hold_gains"])
      config.hold_gains.push_back({gain["match"].as<std::string>(), gain["kp"].as<double>(), gain["kd"].as<double>()});
    if (const YAML::Node grasp = root["grasp"]) {
      GraspConfig& g = config.grasp;
      auto read = [&](const char* key, double& value) {
        if (grasp[key]) value = grasp[key].as<double>();
      };
      read("close_threshold", g.close_threshold);
      read("open_threshold", g.open_threshold);
      read("max_force", g.max_force);
      read("max_object_mass", g.max_object_mass);
      read("slip_distance", g.slip_distance);
      for (const auto& hand : grasp["hands"])
        g.hands.push_back({hand["name"].as<std::string>(), hand["links"].as<std::vector<std::string>>(),
                           hand["closing_joints"].as<std::vector<std::string>>()});
    }
    return config;
  } catch (const std::exception& e) {
    throw std::runtime_error("robot file " + yaml_path + ": " + e.what());
  }
}
}  // namespace bullet_sim
