#pragma once
// Named joint goals: arm postures and hand grips, in degrees, in the controller's joint orders.
// Arm presets are written for the left arm; the right arm's come from them through the robot's
// mirror-table signs, the same signs that mirror a behavior file.

#include <optional>
#include <string>
#include <vector>

namespace behavior_nodes_plugins {

// Chooses authored joint angles instead of a preset.
constexpr const char* kCustomPreset = "custom";

// "home", "ready", "tuck" (and "custom").
const std::vector<std::string>& armPresetNames();
// "open", "close", "half_close", "pinch" (and "custom").
const std::vector<std::string>& handGripNames();

// Left-arm joint angles (deg) of a preset, in the order shoulder_pitch, shoulder_roll,
// shoulder_yaw, elbow, wrist_yaw, wrist_pitch, wrist_roll; nullopt for an unknown name.
std::optional<std::vector<double>> leftArmPreset(const std::string& name);
// Left-hand angles (deg) of a grip: thumb_rotation, thumb_flex, index, middle, ring, pinky flex.
std::optional<std::vector<double>> leftHandGrip(const std::string& name);

// The other side's angles: each angle times its sign. Empty when the lengths differ.
std::vector<double> mirrorJointAngles(const std::vector<double>& angles, const std::vector<double>& signs);

}  // namespace behavior_nodes_plugins
