#include "humanoid_wbc/kinematic_robot.h"

namespace humanoid_wbc {

MeasuredState kinematicStart(double time, const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q) {
  MeasuredState state;
  state.time = time;
  state.base_pose = base_pose;
  state.q = q;
  state.qd = Eigen::VectorXd::Zero(q.size());
  return state;
}

void kinematicStep(WholeBodyController& controller, MeasuredState* state, double dt, JointTargets* targets) {
  controller.update(*state, targets);
  state->q = targets->position;
  // The desired model's base: the IK moved it with the joints toward every task of this tick.
  state->base_pose = controller.model().basePose();
  state->time += dt;
}

}  // namespace humanoid_wbc
