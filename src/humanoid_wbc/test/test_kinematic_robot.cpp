// The kinematic robot the preview runs the controller on: it is exactly where the controller
// commanded, so a walk ends on its plan and an arm reaches its goal, with no simulator.
#include <gtest/gtest.h>

#include "controller_loop.h"
#include "humanoid_wbc/kinematic_robot.h"

namespace humanoid_wbc {
namespace {

using test::ControllerLoop;

TEST(KinematicRobot, StartsAtRestWhereTheRobotStands) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() << 1.0, -2.0, 0.9;
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(5, 0.25);
  const MeasuredState start = kinematicStart(12.5, base, q);
  EXPECT_DOUBLE_EQ(start.time, 12.5);
  EXPECT_TRUE(start.base_pose.isApprox(base));
  EXPECT_TRUE(start.q.isApprox(q));
  EXPECT_EQ(start.qd.size(), 5);
  EXPECT_DOUBLE_EQ(start.qd.norm(), 0.0);
  EXPECT_EQ(start.effort.size(), 0);  // unknown: no balance estimate from torques
}

TEST_F(ControllerLoop, EachStepTakesTheTargetsAndTheIkBaseExactly) {
  const double before = state.time;
  tick();
  EXPECT_NEAR(state.time, before + 0.002, 1e-12);
  EXPECT_TRUE(state.q.isApprox(targets.position));
  EXPECT_TRUE(state.base_pose.isApprox(controller->model().basePose()));
}

TEST_F(ControllerLoop, AKinematicWalkEndsOnItsPlanAndMovesTheBaseAlong) {
  for (int i = 0; i < 500; ++i) tick();
  const RobotModel& model = controller->model();
  const double start_x = state.base_pose.translation().x();
  const PlannedFootstep left = stepAhead(FootSide::Left, 0.3), right = stepAhead(FootSide::Right, 0.3);
  controller->submitFootsteps("walk", {left, right}, false);
  const CommandStatusUpdate walked = runUntilDone("walk", 15.0);
  ASSERT_EQ(walked.state, CommandState::Completed) << walked.reason;
  EXPECT_TRUE(controller->fallen().empty());
  const Eigen::Vector3d left_sole = model.linkPose(model.linkIndex("left_sole_frame")).translation();
  EXPECT_NEAR(left_sole.x(), left.sole_pose.translation().x(), 0.005);
  EXPECT_NEAR(left_sole.y(), left.sole_pose.translation().y(), 0.005);
  EXPECT_NEAR(state.base_pose.translation().x() - start_x, 0.3, 0.03);
}

TEST_F(ControllerLoop, AKinematicReachPutsThePalmOnItsGoal) {
  const PartCommand reach = palmGoal("reach", BodyPart::RightArm, {0.1, -0.05, 0.2});
  controller->submit(reach);
  ASSERT_EQ(runUntilDone("reach", 4.0).state, CommandState::Completed);
  const RobotModel& model = controller->model();
  const Eigen::Vector3d palm =
      model.linkPose(model.linkIndex(bodyPartInfo(BodyPart::RightArm).control_frame)).translation();
  EXPECT_LT((palm - reach.waypoints[0].pose.translation()).norm(), 0.005);
}

}  // namespace
}  // namespace humanoid_wbc
