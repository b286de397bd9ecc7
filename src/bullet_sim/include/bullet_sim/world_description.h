// A world as authored in config/worlds/<name>.yaml: the robot's start pose and a list of objects,
// each a type with numeric and text parameters. Randomization from a seed happens here, once,
// so the physics never sees anything but concrete values.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace bullet_sim {
struct ObjectDescription {
  std::string name;
  std::string type;  // box, ball, cylinder, bottle, cup, capsule, person, table, bin, door
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::map<std::string, double> numbers;     // nested YAML maps flattened: "closer.stiffness"
  std::map<std::string, std::string> texts;  // e.g. hinge_side: right, opens: pull
  std::map<std::string, double> randomize;   // key -> half range (pose keys: x, y, z, yaw_deg)

  double number(const std::string& key, double fallback) const;
  std::string text(const std::string& key, const std::string& fallback) const;
};

struct WorldDescription {
  std::string name;
  uint32_t seed = 0;
  Eigen::Isometry3d robot_start = Eigen::Isometry3d::Identity();  // pose of the soles' midpoint on the floor
  std::map<std::string, double> robot_randomize;
  std::vector<ObjectDescription> objects;
};

// Parses a world file. Throws std::runtime_error with the file and reason on bad input.
WorldDescription loadWorldFile(const std::string& path);
// Parses one object entry (YAML mapping text), as the add-object service receives it.
ObjectDescription parseObjectYaml(const std::string& yaml_text);

// Seed 0 leaves the nominal world; any other seed draws every `randomize` entry uniformly
// within its half range, in a fixed order, so a seed always reproduces the same world.
WorldDescription randomized(const WorldDescription& nominal, uint32_t seed);
}  // namespace bullet_sim
