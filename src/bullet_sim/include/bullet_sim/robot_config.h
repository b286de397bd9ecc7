// The simulated robot's parameters (config/robots/<robot>.yaml): its URDF, standing pose and
// the gains of the stand-in joint-hold controller.
#pragma once

#include "bullet_sim/joint_servo.h"

#include <map>
#include <string>
#include <vector>

namespace bullet_sim {
struct HoldGain {
  std::string match;  // joint-name substring; "" matches every joint
  double kp = 0.0, kd = 0.0;
};

struct HandConfig {
  std::string name;                         // "left", "right"
  std::vector<std::string> links;           // links whose contact can start a grasp; the first (the palm) holds
  std::vector<std::string> closing_joints;  // their mean commanded position says closed/open
};

struct GraspConfig {
  std::vector<HandConfig> hands;  // none: grasps are plain contacts
  double close_threshold = 0.8;   // rad
  double open_threshold = 0.4;    // rad
  double max_force = 150.0;       // N per constraint axis
  double max_object_mass = 5.0;   // kg
  double slip_distance = 0.03;    // m
};

struct RobotConfig {
  std::string urdf_xml;  // empty: a world without the robot (physics tests)
  std::string urdf_path;
  std::string base_link = "pelvis";
  std::map<std::string, double> home_pose;
  // Frames on the soles; the world file's robot start pose places their midpoint.
  std::vector<std::string> sole_frames{"left_sole_frame", "right_sole_frame"};
  std::vector<HoldGain> hold_gains;
  GraspConfig grasp;

  // Target holding `joint` at its home position with the first matching gains.
  JointTarget holdTarget(const std::string& joint) const;
};

// Reads the robot YAML and the URDF it names (relative to the YAML file). Throws std::runtime_error.
RobotConfig loadRobotConfig(const std::string& yaml_path);
}  // namespace bullet_sim
