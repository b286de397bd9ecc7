#pragma once
// Shared by the walking gtests: the robot's parameters from config/robots/humanoid_walking.yaml,
// footstep plans (straight, sideways, turning), and a run loop that records every reference.

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "humanoid_wbc/balance_stabilizer.h"
#include "humanoid_wbc/walking_pattern_generator.h"

#ifndef HUMANOID_WBC_CONFIG_DIR
#define HUMANOID_WBC_CONFIG_DIR "../../../config"
#endif

namespace humanoid_wbc {
namespace walking_test {

constexpr double kDt = 0.002;

// The scalar entries of one top-level block of a flat YAML file (`block:` then `  key: value`).
inline std::map<std::string, double> readYamlBlock(const std::string& path, const std::string& block) {
  std::ifstream file(path);
  std::map<std::string, double> values;
  std::string line;
  bool inside = false;
  while (std::getline(file, line)) {
    const std::string content = line.substr(0, line.find('#'));
    if (content.find_first_not_of(" \t") == std::string::npos) continue;
    const bool indented = content[0] == ' ';
    if (!indented) {
      inside = content.rfind(block + ":", 0) == 0;
      continue;
    }
    if (!inside) continue;
    const auto colon = content.find(':');
    if (colon == std::string::npos) continue;
    std::string key = content.substr(0, colon);
    key.erase(0, key.find_first_not_of(" \t"));
    std::istringstream value(content.substr(colon + 1));
    double number;
    if (value >> number) values[key] = number;
  }
  return values;
}

inline std::string walkingConfigPath() {
  return std::string(HUMANOID_WBC_CONFIG_DIR) + "/robots/humanoid_walking.yaml";
}

inline WalkingParameters robotWalkingParameters() {
  const auto v = readYamlBlock(walkingConfigPath(), "walking");
  WalkingParameters p;
  auto set = [&](const char* key, double& field) {
    const auto it = v.find(key);
    if (it != v.end())
      field = it->second;
    else
      ADD_FAILURE() << "walking." << key << " missing in " << walkingConfigPath();
  };
  set("com_height", p.com_height);
  set("gravity", p.gravity);
  set("default_swing_duration", p.default_swing_duration);
  set("default_transfer_duration", p.default_transfer_duration);
  set("default_swing_height", p.default_swing_height);
  set("initial_transfer_duration", p.initial_transfer_duration);
  set("final_transfer_duration", p.final_transfer_duration);
  set("preview_horizon", p.preview_horizon);
  set("nominal_step_width", p.nominal_step_width);
  set("max_step_length", p.max_step_length);
  set("max_step_width", p.max_step_width);
  set("min_step_width", p.min_step_width);
  set("max_step_yaw_deg", p.max_step_yaw_deg);
  set("max_step_height", p.max_step_height);
  return p;
}

inline BalanceStabilizerParameters robotBalanceParameters() {
  const auto v = readYamlBlock(walkingConfigPath(), "balance");
  BalanceStabilizerParameters p;
  auto set = [&](const char* key, double& field) {
    const auto it = v.find(key);
    if (it != v.end())
      field = it->second;
    else
      ADD_FAILURE() << "balance." << key << " missing in " << walkingConfigPath();
  };
  set("dcm_gain", p.dcm_gain);
  set("offset_leak", p.offset_leak);
  set("max_com_offset", p.max_com_offset);
  set("max_zmp_offset", p.max_zmp_offset);
  set("zmp_margin", p.zmp_margin);
  set("sole_front", p.sole_front);
  set("sole_back", p.sole_back);
  set("sole_half_width", p.sole_half_width);
  return p;
}

inline Eigen::Isometry3d solePose(double x, double y, double yaw = 0.0, double z = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << x, y, z;
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

inline PlannedFootstep step(FootSide side, const Eigen::Isometry3d& pose, const std::string& id = "plan") {
  PlannedFootstep s;
  s.side = side;
  s.sole_pose = pose;
  s.command_id = id;
  return s;
}

// Feet side by side at the origin, nominal width apart, CoM above their middle.
inline void resetStanding(WalkingPatternGenerator& generator) {
  const double w = generator.parameters().nominal_step_width;
  generator.reset(solePose(0, w / 2), solePose(0, -w / 2), Eigen::Vector3d(0, 0, generator.parameters().com_height));
}

// Straight ahead until both feet are `distance` forward, each step `length` past the stance foot.
inline std::vector<PlannedFootstep> straightPlan(double distance, double length, double width) {
  std::vector<PlannedFootstep> plan;
  double x = 0.0;
  FootSide side = FootSide::Left;
  while (x < distance - 1e-9) {
    x = std::min(distance, x + length);
    plan.push_back(step(side, solePose(x, side == FootSide::Left ? width / 2 : -width / 2)));
    side = side == FootSide::Left ? FootSide::Right : FootSide::Left;
  }
  plan.push_back(step(side, solePose(distance, side == FootSide::Left ? width / 2 : -width / 2)));
  return plan;
}

// Sideways to the left: the left foot opens by `stride`, the right one closes up.
inline std::vector<PlannedFootstep> sidewaysPlan(double distance, double stride, double width) {
  std::vector<PlannedFootstep> plan;
  for (double y = 0.0; y < distance - 1e-9;) {
    y = std::min(distance, y + stride);
    plan.push_back(step(FootSide::Left, solePose(0, y + width / 2)));
    plan.push_back(step(FootSide::Right, solePose(0, y - width / 2)));
  }
  return plan;
}

// Turning in place about the feet's middle, counter-clockwise: left foot first, then the right.
inline std::vector<PlannedFootstep> turningPlan(double angle, double per_step, double width) {
  std::vector<PlannedFootstep> plan;
  const int pairs = static_cast<int>(std::ceil(angle / per_step - 1e-9));
  for (int k = 1; k <= pairs; ++k) {
    const double yaw = angle * k / pairs;
    const Eigen::Vector2d left = Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(0, width / 2);
    plan.push_back(step(FootSide::Left, solePose(left.x(), left.y(), yaw)));
    plan.push_back(step(FootSide::Right, solePose(-left.x(), -left.y(), yaw)));
  }
  return plan;
}

// Runs until the generator stops walking (plus `settle` seconds), recording each reference.
inline std::vector<WalkingReference> runToRest(WalkingPatternGenerator& generator, double settle = 1.5,
                                               double limit = 120.0) {
  std::vector<WalkingReference> trace;
  double rest_time = 0.0;
  for (double t = 0.0; t < limit; t += kDt) {
    trace.push_back(generator.update());
    if (generator.isWalking())
      rest_time = 0.0;
    else if ((rest_time += kDt) >= settle)
      break;
  }
  return trace;
}

inline bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  return (BalanceStabilizer::clampToPolygon(polygon, p) - p).norm() < 1e-12;
}

}  // namespace walking_test
}  // namespace humanoid_wbc
