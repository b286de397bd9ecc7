#include "behavior_nodes_plugins/joint_presets.h"

#include <map>

namespace behavior_nodes_plugins {

namespace {

// Left arm, degrees: shoulder_pitch, shoulder_roll, shoulder_yaw, elbow, wrist_yaw, wrist_pitch, wrist_roll.
// Negative shoulder pitch raises the arm forward, positive roll moves it outward, negative elbow bends it.
const std::map<std::string, std::vector<double>>& armPresets() {
  static const std::map<std::string, std::vector<double>> presets = {
      {"home", {0.0, 8.59, 0.0, -22.92, 0.0, 0.0, 0.0}},    // the standing pose: arm hanging, elbow soft
      {"ready", {-30.0, 10.0, 0.0, -70.0, 0.0, 0.0, 0.0}},  // hand in front of the hip, ready to reach
      {"tuck", {10.0, 5.0, 0.0, -110.0, 0.0, 0.0, 0.0}},    // forearm folded up, clear of walls and doors
  };
  return presets;
}

// Left hand, degrees: thumb_rotation, thumb_flex (negative closes), index, middle, ring, pinky flex.
// The simulator holds an object while the four fingers' mean flexion is past 0.8 rad (45.8 deg):
// close holds, half_close and pinch (thumb on index) shape the hand without holding.
const std::map<std::string, std::vector<double>>& handGrips() {
  static const std::map<std::string, std::vector<double>> grips = {
      {"open", {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}},
      {"close", {60.0, -50.0, 90.0, 90.0, 90.0, 90.0}},
      {"half_close", {30.0, -25.0, 40.0, 40.0, 40.0, 40.0}},
      {"pinch", {80.0, -40.0, 55.0, 15.0, 10.0, 10.0}},
  };
  return grips;
}

std::vector<std::string> namesOf(const std::map<std::string, std::vector<double>>& table,
                                 const std::vector<std::string>& order) {
  std::vector<std::string> names;
  for (const auto& name : order)
    if (table.count(name)) names.push_back(name);
  return names;
}

std::optional<std::vector<double>> lookup(const std::map<std::string, std::vector<double>>& table,
                                          const std::string& name) {
  auto found = table.find(name);
  if (found == table.end()) return std::nullopt;
  return found->second;
}

}  // namespace

const std::vector<std::string>& armPresetNames() {
  static const std::vector<std::string> names = namesOf(armPresets(), {"home", "ready", "tuck"});
  return names;
}

const std::vector<std::string>& handGripNames() {
  static const std::vector<std::string> names = namesOf(handGrips(), {"open", "close", "half_close", "pinch"});
  return names;
}

std::optional<std::vector<double>> leftArmPreset(const std::string& name) { return lookup(armPresets(), name); }
std::optional<std::vector<double>> leftHandGrip(const std::string& name) { return lookup(handGrips(), name); }

std::vector<double> mirrorJointAngles(const std::vector<double>& angles, const std::vector<double>& signs) {
  if (angles.size() != signs.size()) return {};
  std::vector<double> mirrored(angles.size());
  for (std::size_t i = 0; i < angles.size(); ++i) mirrored[i] = angles[i] * signs[i];
  return mirrored;
}

}  // namespace behavior_nodes_plugins
