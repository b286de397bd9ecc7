#pragma once
// A perfect robot for the whole-body controller: every joint and the floating base are exactly
// where the controller commanded them on its last tick. No physics, no simulator: what the
// controller's own model says its commands do. The kinematic preview (wbc_preview) runs the
// controller on one to show the operator where an action would take the robot, and the core gtests
// run their command logic on one. No ROS.

#include "humanoid_wbc/whole_body_controller.h"

namespace humanoid_wbc {

// The state a kinematic robot starts in: time, base pose and joints as measured on the real robot
// (velocities zero, efforts unknown).
MeasuredState kinematicStart(double time, const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q);

// One control tick: the controller reads *state and commands the next one, which *state becomes
// (joints at their position targets, the base where the IK put it), dt seconds later.
void kinematicStep(WholeBodyController& controller, MeasuredState* state, double dt, JointTargets* targets);

}  // namespace humanoid_wbc
