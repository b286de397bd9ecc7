#include <gtest/gtest.h>

#include "controller_loop.h"

namespace humanoid_wbc {
namespace {

using test::ControllerLoop;

TEST_F(ControllerLoop, ReachableHandTargetCompletesWithinTolerance) {
  controller->submit(palmGoal("reach", BodyPart::LeftArm, {0.15, 0.0, 0.15}));
  const CommandStatusUpdate status = runUntilDone("reach", 4.0);
  EXPECT_EQ(status.state, CommandState::Completed) << status.reason;
  EXPECT_LT(status.position_error, 0.005);
  EXPECT_LT(status.orientation_error_deg, 1.0);
}

TEST_F(ControllerLoop, UnreachableTargetFailsWithTheRemainingError) {
  controller->submit(palmGoal("far", BodyPart::RightArm, {1.2, -0.3, 0.0}));
  const CommandStatusUpdate status = runUntilDone("far", 5.0);
  ASSERT_EQ(status.state, CommandState::Failed);
  EXPECT_GT(status.position_error, 0.3);
  EXPECT_NE(status.reason.find("position error"), std::string::npos) << status.reason;
  EXPECT_NE(status.reason.find("out of reach"), std::string::npos) << status.reason;
}

TEST_F(ControllerLoop, OverrideAbortsTheHeldCommandAndQueueWaits) {
  controller->submit(palmGoal("first", BodyPart::LeftArm, {0.1, 0.0, 0.1}));
  tick();
  PartCommand second = palmGoal("second", BodyPart::LeftArm, {0.1, 0.1, 0.1});
  controller->submit(second);
  PartCommand third = palmGoal("third", BodyPart::LeftArm, {0.12, 0.02, 0.12});
  third.queue = true;
  controller->submit(third);
  tick();
  EXPECT_EQ(last["first"].state, CommandState::Aborted);
  EXPECT_EQ(last["first"].reason, "replaced by second");
  EXPECT_EQ(last["third"].state, CommandState::Queued);
  EXPECT_EQ(runUntilDone("second", 4.0).state, CommandState::Completed);
  const CommandStatusUpdate third_status = runUntilDone("third", 4.0);
  EXPECT_EQ(third_status.state, CommandState::Completed) << third_status.reason;
}

TEST_F(ControllerLoop, JointspaceNeckAndUnknownFrameAndStop) {
  controller->submit(neckTurn("look", 0.5));
  PartCommand bad = palmGoal("bad", BodyPart::RightArm, {0, 0, 0});
  bad.waypoints[0].frame_id = "no_such_frame";
  controller->submit(bad);
  tick();
  EXPECT_EQ(last["bad"].state, CommandState::Failed);
  EXPECT_NE(last["bad"].reason.find("no_such_frame"), std::string::npos);
  EXPECT_EQ(runUntilDone("look", 3.0).state, CommandState::Completed);
  const int yaw = controller->model().jointIndex("neck_yaw");
  EXPECT_NEAR(state.q(yaw), 0.3, 1e-6);

  controller->submit(palmGoal("long", BodyPart::LeftArm, {0.1, 0.0, 0.1}));
  tick();
  controller->stop({});
  tick();
  EXPECT_EQ(last["long"].state, CommandState::Aborted);
}

TEST_F(ControllerLoop, InvalidCommandsFailAtOnceNamingTheProblem) {
  PartCommand wrong;
  wrong.id = "wrong";
  wrong.part = BodyPart::LeftArm;
  wrong.joint_positions = {0.1, 0.2};
  controller->submit(wrong);
  tick();
  EXPECT_EQ(last["wrong"].state, CommandState::Failed);
  EXPECT_NE(last["wrong"].reason.find("expected 7 joint_positions"), std::string::npos) << last["wrong"].reason;
}

TEST_F(ControllerLoop, APlanOnTargetCompletesWithoutCorrectiveStepsAndReportsTheFootError) {
  ControllerParameters parameters = test::testParameters(controller->model());
  parameters.stance_correction.max_steps = 4;
  restartWith(parameters);
  const RobotModel& model = controller->model();
  const PlannedFootstep step = stepAhead(FootSide::Left, 0.1);
  controller->submitFootsteps("walk", {step}, false);
  const CommandStatusUpdate done = runUntilDone("walk", 10.0);
  ASSERT_EQ(done.state, CommandState::Completed) << done.reason;
  // The perfect robot puts the foot where the plan says: nothing to correct, and it says so.
  EXPECT_LT(done.position_error, 1e-3);
  EXPECT_LT(done.orientation_error_deg, 0.1);
  EXPECT_FALSE(controller->walking());
  const Eigen::Isometry3d left = flattenedPose(model.linkPose(model.linkIndex("left_sole_frame")));
  EXPECT_LT((left.translation() - step.sole_pose.translation()).head<2>().norm(), 1e-3);
}

TEST_F(ControllerLoop, ThePelvisGoesLowerWhileAPlanWalksAndBackUpAfter) {
  ControllerParameters parameters = test::testParameters(controller->model());
  parameters.walking_pelvis_drop = 0.03;
  restartWith(parameters);
  for (int i = 0; i < 500; ++i) tick();  // the start's weight shift keeps the standing height
  const double standing = controller->model().basePose().translation().z();
  controller->submitFootsteps("walk", {stepAhead(FootSide::Left, 0.1), stepAhead(FootSide::Right, 0.1)}, false);
  double lowest = standing;
  for (int i = 0; i < 4000 && last["walk"].state < CommandState::Completed; ++i) {
    tick();
    lowest = std::min(lowest, controller->model().basePose().translation().z());
  }
  ASSERT_EQ(last["walk"].state, CommandState::Completed) << last["walk"].reason;
  EXPECT_NEAR(lowest, standing - 0.03, 0.005);
  for (int i = 0; i < 600; ++i) tick();
  EXPECT_NEAR(controller->model().basePose().translation().z(), standing, 0.003);
}

TEST_F(ControllerLoop, TheWalkingGainsComeInWhileAPlanWalksAndGoAfter) {
  ControllerParameters parameters = test::testParameters(controller->model());
  parameters.walking_gains = {{"knee", 3000.0, 50.0}};
  restartWith(parameters);
  const int knee = controller->model().jointIndex("left_knee");
  const int hip = controller->model().jointIndex("left_hip_pitch");
  for (int i = 0; i < 500; ++i) tick();
  const double standing_knee_kp = gainsFor(parameters.gains, "left_knee").kp;
  const double hip_kp = targets.kp(hip);
  EXPECT_DOUBLE_EQ(targets.kp(knee), standing_knee_kp);
  controller->submitFootsteps("walk", {stepAhead(FootSide::Left, 0.1), stepAhead(FootSide::Right, 0.1)}, false);
  double stiffest = 0.0;
  for (int i = 0; i < 4000 && last["walk"].state < CommandState::Completed; ++i) {
    tick();
    stiffest = std::max(stiffest, targets.kp(knee));
    EXPECT_DOUBLE_EQ(targets.kp(hip), hip_kp);  // not matched: its own gains throughout
  }
  ASSERT_EQ(last["walk"].state, CommandState::Completed) << last["walk"].reason;
  EXPECT_DOUBLE_EQ(stiffest, 3000.0);
  for (int i = 0; i < 600; ++i) tick();
  EXPECT_DOUBLE_EQ(targets.kp(knee), standing_knee_kp);
  EXPECT_DOUBLE_EQ(targets.kd(knee), gainsFor(parameters.gains, "left_knee").kd);
}

TEST_F(ControllerLoop, AFallFailsTheWalkAndThePartCommandsAndRefusesNewPlans) {
  const PlannedFootstep step = stepAhead(FootSide::Left, 0.1);
  controller->submitFootsteps("walk", {step}, false);
  controller->submit(neckTurn("look", 3.0));
  for (int i = 0; i < 100; ++i) tick();
  ASSERT_EQ(last["walk"].state, CommandState::Queued);
  EXPECT_TRUE(controller->fallen().empty());

  // The measured pelvis lies 0.5 m lower: the robot is down.
  state.base_pose.translation().z() -= 0.5;
  controller->update(state, &targets);
  for (const auto& update : controller->takeStatusUpdates()) last[update.command_id] = update;
  EXPECT_EQ(last["walk"].state, CommandState::Failed);
  EXPECT_NE(last["walk"].reason.find("the robot fell (pelvis 0.51 m above the soles"), std::string::npos)
      << last["walk"].reason;
  EXPECT_EQ(last["look"].state, CommandState::Failed);
  EXPECT_NE(last["look"].reason.find("the robot fell"), std::string::npos) << last["look"].reason;

  controller->submitFootsteps("again", {step}, false);
  for (const auto& update : controller->takeStatusUpdates()) last[update.command_id] = update;
  EXPECT_EQ(last["again"].state, CommandState::Failed);
  EXPECT_NE(last["again"].reason.find("the robot fell"), std::string::npos) << last["again"].reason;
}

TEST_F(ControllerLoop, ALegLiftsOnlyOnceTheWeightIsOverTheOtherFootAndHoldGivesItBack) {
  const RobotModel& model = controller->model();
  const int left_sole = model.linkIndex("left_sole_frame"), right_sole = model.linkIndex("right_sole_frame");
  const Eigen::Isometry3d left = model.linkPose(left_sole);
  const Eigen::Vector2d right = model.linkPose(right_sole).translation().head<2>();
  const PartCommand lift = leftSoleTo("lift", Eigen::Translation3d(0, 0, 0.05) * left, 1.0);
  for (int i = 0; i < 500; ++i) tick();  // the start's weight shift between the feet ends
  ASSERT_FALSE(controller->walking());
  controller->submit(lift);
  for (int i = 0; i < 400; ++i) tick();  // 0.8 s: still shifting the weight
  EXPECT_FALSE(last.count("lift") && last["lift"].state == CommandState::Executing);
  EXPECT_NEAR(model.linkPose(left_sole).translation().z(), left.translation().z(), 1e-3);
  const CommandStatusUpdate status = runUntilDone("lift", 4.0);
  ASSERT_EQ(status.state, CommandState::Completed) << status.reason;
  EXPECT_NEAR(model.linkPose(left_sole).translation().z(), left.translation().z() + 0.05, 0.005);
  EXPECT_LT((controller->comReference().head<2>() - right).norm(), 0.02);

  controller->submit(leftSoleTo("lower", left, 1.0));
  ASSERT_EQ(runUntilDone("lower", 4.0).state, CommandState::Completed);
  PartCommand hold;
  hold.id = "give back";
  hold.part = BodyPart::LeftLeg;
  hold.mode = CommandMode::Hold;
  controller->submit(hold);
  ASSERT_EQ(runUntilDone("give back", 1.0).state, CommandState::Completed);
  for (int i = 0; i < 1000; ++i) tick();  // the CoM goes back between the feet
  const Eigen::Vector2d middle = 0.5 * (left.translation().head<2>() + right);
  EXPECT_LT((controller->comReference().head<2>() - middle).norm(), 0.01);
  // Both feet stand again: footstep plans are accepted.
  PlannedFootstep step;
  step.side = FootSide::Left;
  step.sole_pose = flattenedPose(left);
  step.sole_pose.translation().x() += 0.1;
  controller->submitFootsteps("walk", {step}, false);
  tick();
  EXPECT_EQ(last["walk"].state, CommandState::Queued) << last["walk"].reason;
}

}  // namespace
}  // namespace humanoid_wbc
