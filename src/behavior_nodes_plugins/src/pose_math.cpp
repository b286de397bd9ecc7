#include "behavior_nodes_plugins/pose_math.h"

#include <cmath>

namespace behavior_nodes_plugins {

double degreesToRadians(double degrees) { return degrees * M_PI / 180.0; }
double radiansToDegrees(double radians) { return radians * 180.0 / M_PI; }

std::vector<double> degreesToRadians(const std::vector<double>& degrees) {
  std::vector<double> radians;
  radians.reserve(degrees.size());
  for (double d : degrees) radians.push_back(degreesToRadians(d));
  return radians;
}

Eigen::Isometry3d poseFromXyzRpyDeg(double x, double y, double z, double roll_deg, double pitch_deg, double yaw_deg) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  pose.linear() = (Eigen::AngleAxisd(degreesToRadians(yaw_deg), Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(degreesToRadians(pitch_deg), Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(degreesToRadians(roll_deg), Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

Eigen::Isometry3d poseFromList(const std::vector<double>& pose) {
  return poseFromXyzRpyDeg(pose[0], pose[1], pose[2], pose[3], pose[4], pose[5]);
}

double headingOf(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x_axis = pose.linear().col(0);
  return std::atan2(x_axis.y(), x_axis.x());
}

double wrapAngle(double radians) {
  double wrapped = std::remainder(radians, 2.0 * M_PI);
  return wrapped <= -M_PI ? wrapped + 2.0 * M_PI : wrapped;
}

}  // namespace behavior_nodes_plugins
