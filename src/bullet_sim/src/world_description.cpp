#include "bullet_sim/world_description.h"

#include "bullet_sim/seeded_random.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace bullet_sim {
namespace {
constexpr double kDeg = M_PI / 180.0;

// Pose keys: x y z (m) roll_deg pitch_deg yaw_deg. Missing keys are zero.
Eigen::Isometry3d parsePose(const YAML::Node& node) {
  auto get = [&](const char* key) { return node && node[key] ? node[key].as<double>() : 0.0; };
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(get("x"), get("y"), get("z"));
  pose.linear() = (Eigen::AngleAxisd(get("yaw_deg") * kDeg, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(get("pitch_deg") * kDeg, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(get("roll_deg") * kDeg, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

void flatten(const YAML::Node& node, const std::string& prefix, ObjectDescription& out) {
  for (const auto& entry : node) {
    const std::string key = prefix + entry.first.as<std::string>();
    const YAML::Node& value = entry.second;
    if (value.IsMap()) {
      flatten(value, key + ".", out);
      continue;
    }
    if (!value.IsScalar()) throw std::runtime_error("object parameter '" + key + "' must be a number, text or map");
    try {
      out.numbers[key] = value.as<double>();
    } catch (const YAML::BadConversion&) {
      out.texts[key] = value.as<std::string>();
    }
  }
}

std::map<std::string, double> parseRandomize(const YAML::Node& node) {
  std::map<std::string, double> out;
  if (node)
    for (const auto& entry : node) out[entry.first.as<std::string>()] = entry.second.as<double>();
  return out;
}

ObjectDescription parseObject(const YAML::Node& node) {
  if (!node.IsMap() || !node["name"] || !node["type"])
    throw std::runtime_error("an object needs at least 'name' and 'type'");
  ObjectDescription object;
  object.name = node["name"].as<std::string>();
  object.type = node["type"].as<std::string>();
  object.pose = parsePose(node["pose"]);
  object.randomize = parseRandomize(node["randomize"]);
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (key == "name" || key == "type" || key == "pose" || key == "randomize") continue;
    YAML::Node single;
    single[key] = entry.second;
    flatten(single, "", object);
  }
  return object;
}

// Applies one randomization draw to a pose (x, y, z, yaw_deg keys) or reports false.
bool perturbPose(const std::string& key, double delta, Eigen::Isometry3d& pose) {
  if (key == "x" || key == "y" || key == "z") {
    pose.translation()[key[0] - 'x'] += delta;
    return true;
  }
  if (key == "yaw_deg") {
    pose.linear() = Eigen::AngleAxisd(delta * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
    return true;
  }
  return false;
}
}  // namespace

double ObjectDescription::number(const std::string& key, double fallback) const {
  auto it = numbers.find(key);
  return it == numbers.end() ? fallback : it->second;
}

std::string ObjectDescription::text(const std::string& key, const std::string& fallback) const {
  auto it = texts.find(key);
  return it == texts.end() ? fallback : it->second;
}

WorldDescription loadWorldFile(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    WorldDescription world;
    world.name = root["name"] ? root["name"].as<std::string>() : path;
    if (const YAML::Node robot = root["robot"]) {
      world.robot_start = parsePose(robot["pose"]);
      world.robot_randomize = parseRandomize(robot["randomize"]);
    }
    for (const auto& object : root["objects"]) world.objects.push_back(parseObject(object));
    return world;
  } catch (const std::exception& e) {
    throw std::runtime_error("world file " + path + ": " + e.what());
  }
}

ObjectDescription parseObjectYaml(const std::string& yaml_text) {
  try {
    return parseObject(YAML::Load(yaml_text));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("object description: ") + e.what());
  }
}

WorldDescription randomized(const WorldDescription& nominal, uint32_t seed) {
  WorldDescription world = nominal;
  world.seed = seed;
  if (seed == 0) return world;
  SeededRandom random(seed);
  // std::map iterates in key order, so the draw sequence depends only on the file.
  for (const auto& [key, half_range] : world.robot_randomize)
    perturbPose(key, random.around(0.0, half_range), world.robot_start);
  for (auto& object : world.objects) {
    for (const auto& [key, half_range] : object.randomize) {
      const double delta = random.around(0.0, half_range);
      if (perturbPose(key, delta, object.pose)) continue;
      auto it = object.numbers.find(key);
      if (it == object.numbers.end())
        throw std::runtime_error("object " + object.name + ": randomize names unknown parameter '" + key + "'");
      it->second += delta;
    }
  }
  return world;
}
}  // namespace bullet_sim
