#pragma once
// Authored poses (x, y, z, rollDeg, pitchDeg, yawDeg relative to a parent frame) as Eigen
// transforms. Angles are fixed-axis roll about x, then pitch about y, then yaw about z, which is
// what the Pose mirror rule (negate y, roll, yaw) reflects across the parent's x-z plane.

#include <vector>

#include <Eigen/Geometry>

namespace behavior_nodes_plugins {

double degreesToRadians(double degrees);
double radiansToDegrees(double radians);
std::vector<double> degreesToRadians(const std::vector<double>& degrees);

Eigen::Isometry3d poseFromXyzRpyDeg(double x, double y, double z, double roll_deg, double pitch_deg, double yaw_deg);
// [x, y, z, rollDeg, pitchDeg, yawDeg]; the caller checks the length.
Eigen::Isometry3d poseFromList(const std::vector<double>& pose);

// Heading of the pose's x axis in the world x-y plane (rad).
double headingOf(const Eigen::Isometry3d& pose);
// Wraps an angle into (-pi, pi].
double wrapAngle(double radians);

}  // namespace behavior_nodes_plugins
