#pragma once
// Shared helpers of the core gtests: the humanoid's model and controller parameters.

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "humanoid_wbc/controller_parameters.h"
#include "humanoid_wbc/robot_model.h"

namespace humanoid_wbc::test {

inline std::string humanoidUrdf() {
  std::ifstream file(std::string(HUMANOID_WBC_CONFIG_DIR) + "/robots/humanoid.urdf");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

inline std::unique_ptr<RobotModel> humanoidModel() {
  std::string error;
  return RobotModel::fromUrdf(humanoidUrdf(), "pelvis", &error);
}

// The home pose of humanoid.yaml: slightly bent knees, arms a little out.
inline Eigen::VectorXd homePose(const RobotModel& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.jointCount());
  const std::pair<const char*, double> pose[] = {{"left_hip_pitch", -0.25},    {"left_knee", 0.5},
                                                 {"left_ankle_pitch", -0.25},  {"right_hip_pitch", -0.25},
                                                 {"right_knee", 0.5},          {"right_ankle_pitch", -0.25},
                                                 {"left_shoulder_roll", 0.15}, {"right_shoulder_roll", -0.15},
                                                 {"left_elbow", -0.4},         {"right_elbow", -0.4}};
  for (const auto& [name, value] : pose) q(model.jointIndex(name)) = value;
  return q;
}

inline ControllerParameters testParameters(const RobotModel& model) {
  ControllerParameters p;
  p.gains = {{"", 100.0, 1.0}};
  const Eigen::VectorXd home = homePose(model);
  for (int j = 0; j < model.jointCount(); ++j)
    if (home(j) != 0) p.home_pose[model.jointNames()[j]] = home(j);
  p.part_weights[static_cast<int>(BodyPart::Spine)] = {0.0, 10.0};
  p.part_weights[static_cast<int>(BodyPart::Neck)] = {0.0, 10.0};
  p.part_weights[static_cast<int>(BodyPart::Pelvis)] = {30.0, 100.0};
  p.part_weights[static_cast<int>(BodyPart::LeftLeg)] = {1000.0, 300.0};
  p.part_weights[static_cast<int>(BodyPart::RightLeg)] = {1000.0, 300.0};
  return p;
}

}  // namespace humanoid_wbc::test
