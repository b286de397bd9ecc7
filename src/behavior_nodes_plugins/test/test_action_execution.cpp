// The action executors through the real tree executor against a fake robot injected as their
// RobotContext: when they can execute, what they command, how controller status ends them,
// timeouts (the controller's expected completion included), halting and where their log goes.
#include "tree_runner.h"

#include <tf2_eigen/tf2_eigen.h>

#include "behavior_nodes_plugins/joint_presets.h"
#include "behavior_nodes_plugins/pose_math.h"
#include "behavior_nodes_plugins/walking_limits.h"
#include "fake_robot_link.h"

using namespace behavior_nodes_plugins::test_support;
using behavior_msgs::BodyPartCommand;
using behavior_msgs::CommandStatus;
using behavior_nodes_plugins::poseFromXyzRpyDeg;

namespace {

std::string leaf(const std::string& fields) { return control("Sequence", "Root", {"{" + fields + "}"}); }

const char* kReachLever = R"("type": "ArmAction", "name": "Reach", "side": "right", "mode": "taskspace",
  "parentFrame": "door_lever", "x": 0.1, "y": -0.05, "z": 0.02, "rollDeg": 0.0, "pitchDeg": 90.0, "yawDeg": 0.0,
  "trajectoryDuration": 2.0, "positionTolerance": 0.02, "orientationToleranceDeg": 8.0, "holdPoseInWorld": true)";

std::string lastLog(NodeState& node) {
  auto entries = node.log.entries();
  return entries.empty() ? std::string() : entries.back().text;
}
bool logged(NodeState& node, const std::string& text) {
  for (const auto& entry : node.log.entries())
    if (entry.text.find(text) != std::string::npos) return true;
  return false;
}

Eigen::Isometry3d toEigen(const geometry_msgs::Pose& pose) {
  Eigen::Isometry3d out;
  tf2::fromMsg(pose, out);
  return out;
}

// What a controller would publish: the dry run's limits (0.2 m strides at most 0.4, 0.2 m wide, 30 deg).
behavior_msgs::WalkingLimits walkingLimits() { return behavior_nodes_plugins::dryRunWalkingLimits(); }

class ActionExecution : public ::testing::Test {
 protected:
  ActionExecution() { link.limits = walkingLimits(); }
  FakeRobot robot;
  FakeRobotLink& link = robot.link;
  RobotContext* context = &robot.context;
};

}  // namespace

TEST_F(ActionExecution, AMissingFrameMakesCanExecuteFalseWithItsName) {
  TreeRunner runner(leaf(kReachLever), context);
  runner.tick();
  EXPECT_FALSE(runner.leaf("Reach").leaf.canExecute);
  EXPECT_EQ(runner.leaf("Reach").leaf.cannotExecuteReason, "frame 'door_lever' is not in the tf tree");
  link.frames["door_lever"] = Eigen::Isometry3d::Identity();
  runner.tick();
  EXPECT_TRUE(runner.leaf("Reach").leaf.canExecute);
  EXPECT_EQ(runner.leaf("Reach").leaf.cannotExecuteReason, "");
}

TEST_F(ActionExecution, SideSpecificFramesAreCheckedToo) {
  link.frames["door_lever"] = Eigen::Isometry3d::Identity();
  TreeRunner runner(
      leaf(R"("type": "ScrewPrimitiveAction", "name": "Turn", "side": "right", "objectFrame": "door_lever",
                        "screwAxisPose": [0, 0, 0, 0, 0, 0], "rotationDeg": -45)"),
      context);
  runner.tick();
  EXPECT_EQ(runner.leaf("Turn").leaf.cannotExecuteReason, "frame 'right_palm_frame' is not in the tf tree");
  TreeRunner walk(leaf(R"("type": "WalkAction", "name": "Walk", "parentFrame": "world", "mode": "goal", "x": 1)"),
                  context);
  link.frames["world"] = Eigen::Isometry3d::Identity();
  walk.tick();
  EXPECT_EQ(walk.leaf("Walk").leaf.cannotExecuteReason, "frame 'left_sole_frame' is not in the tf tree");
}

TEST_F(ActionExecution, WithoutAListeningControllerNothingCanExecute) {
  link.listening = false;
  link.frames["world"] = Eigen::Isometry3d::Identity();
  TreeRunner runner(control("Sequence", "Root",
                            {R"({"type": "HandAction", "name": "Close", "side": "left", "grip": "close"})",
                             R"({"type": "WalkAction", "name": "Walk", "parentFrame": "world", "mode": "footsteps",
          "footsteps": [{"side": "left", "x": 0.2, "y": 0.1, "yawDeg": 0}]})"}),
                    context);
  runner.controls().automaticExecution = true;
  runner.tick();
  EXPECT_EQ(runner.leaf("Close").leaf.cannotExecuteReason,
            "no whole-body controller is listening on /wbc/body_part_command");
  EXPECT_EQ(runner.leaf("Walk").leaf.cannotExecuteReason, "no whole-body controller is listening on /wbc/footsteps");
  EXPECT_TRUE(runner.events.empty());
  EXPECT_TRUE(link.commands.empty());
}

TEST_F(ActionExecution, ATaskspaceGoalIsSentInTheWorldAndCompletedStatusSucceeds) {
  const Eigen::Isometry3d lever = poseFromXyzRpyDeg(1.2, -0.3, 1.0, 0.0, 0.0, 90.0);
  link.frames["door_lever"] = lever;
  TreeRunner runner(leaf(kReachLever), context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  const BodyPartCommand& command = link.commands[0];
  EXPECT_EQ(command.part, BodyPartCommand::RIGHT_ARM);
  EXPECT_EQ(command.mode, BodyPartCommand::TASKSPACE);
  EXPECT_EQ(command.queue_mode, BodyPartCommand::OVERRIDE);
  ASSERT_EQ(command.waypoints.size(), 1u);
  EXPECT_EQ(command.waypoints[0].header.frame_id, "world");
  const Eigen::Isometry3d expected = lever * poseFromXyzRpyDeg(0.1, -0.05, 0.02, 0.0, 90.0, 0.0);
  EXPECT_TRUE(toEigen(command.waypoints[0].pose).isApprox(expected, 1e-9));
  EXPECT_DOUBLE_EQ(command.duration, 2.0);
  EXPECT_DOUBLE_EQ(command.position_tolerance, 0.02);
  EXPECT_DOUBLE_EQ(command.orientation_tolerance_deg, 8.0);
  EXPECT_TRUE(command.hold_pose_in_world);
  EXPECT_FALSE(command.command_id.empty());

  link.report(command.command_id, CommandStatus::EXECUTING);
  runner.runFor(1.0);
  EXPECT_TRUE(runner.leaf("Reach").leaf.isExecuting);
  link.report(command.command_id, CommandStatus::COMPLETED, "", 0.004, 1.5);
  runner.runUntilStopped(1.0);
  EXPECT_EQ(runner.order(), "start Reach | success Reach | done ");
  EXPECT_EQ(lastLog(runner.leaf("Reach")), "completed in 1.02 s (position error 0.004 m, orientation error 1.5 deg)");
}

TEST_F(ActionExecution, FailedStatusFailsTheActionAndLogsTheControllersReason) {
  link.frames["door_lever"] = Eigen::Isometry3d::Identity();
  TreeRunner runner(leaf(kReachLever), context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  link.report(link.commands[0].command_id, CommandStatus::FAILED, "goal beyond the arm's reach", 0.081, 12.0);
  runner.runUntilStopped(1.0);
  EXPECT_EQ(runner.order(), "start Reach | failure Reach | halted Reach");
  EXPECT_TRUE(runner.leaf("Reach").leaf.hasFailed);
  EXPECT_TRUE(
      logged(runner.leaf("Reach"),
             "controller failed: goal beyond the arm's reach (position error 0.081 m, orientation error 12.0 deg)"));
}

TEST_F(ActionExecution, AbortedStatusFailsWithTheReason) {
  TreeRunner runner(leaf(R"("type": "HandAction", "name": "Close", "side": "left", "grip": "close")"), context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  link.report(link.commands[0].command_id, CommandStatus::ABORTED, "overridden by another command");
  runner.runUntilStopped(1.0);
  EXPECT_EQ(runner.order(), "start Close | failure Close | halted Close");
  EXPECT_TRUE(logged(runner.leaf("Close"), "aborted by the controller: overridden by another command"));
}

TEST_F(ActionExecution, ALostControllerFailsTheRunningActionAtOnceAndAReturnedOneIsUsedAgain) {
  const char* kClose = R"("type": "HandAction", "name": "Close", "side": "left", "grip": "close")";
  TreeRunner runner(control("Sequence", "Root",
                            {std::string("{") + kClose + "}",
                             R"({"type": "HandAction", "name": "Open", "side": "left", "grip": "open"})"}),
                    context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  link.report(link.commands[0].command_id, CommandStatus::EXECUTING);
  runner.runFor(0.2);
  link.listening = false;  // the controller process died
  runner.runUntilStopped(1.0);
  EXPECT_EQ(runner.order(), "start Close | failure Close | halted Close");
  EXPECT_NEAR(runner.events[1].t - runner.events[0].t, 0.2, 0.05);
  EXPECT_TRUE(logged(runner.leaf("Close"), "controller lost: no whole-body controller listens on"))
      << lastLog(runner.leaf("Close"));
  EXPECT_FALSE(runner.controls().automaticExecution);
  // Nothing can start without one; a restarted controller is used again.
  runner.tick();
  EXPECT_FALSE(runner.leaf("Open").leaf.canExecute);
  link.listening = true;
  runner.controls().nextExecutionIndex = 1;
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 2u);
  link.report(link.commands[1].command_id, CommandStatus::COMPLETED);
  runner.runUntilStopped(1.0);
  EXPECT_FALSE(runner.leaf("Open").leaf.hasFailed);
}

TEST_F(ActionExecution, AFrameThatGoesStaleMidActionStopsAndFailsItWithTheReason) {
  link.frames["door_lever"] = Eigen::Isometry3d::Identity();
  TreeRunner runner(leaf(kReachLever), context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  const std::string id = link.commands[0].command_id;
  link.report(id, CommandStatus::EXECUTING);
  runner.runFor(0.3);
  EXPECT_TRUE(runner.leaf("Reach").leaf.isExecuting);
  const std::string stale = "frame 'door_lever' is stale: its newest transform to 'world' is 1.2 s old (limit 1.0 s)";
  link.frame_problems["door_lever"] = stale;  // its publisher died
  runner.runUntilStopped(1.0);
  EXPECT_EQ(runner.order(), "start Reach | failure Reach | halted Reach");
  EXPECT_NEAR(runner.events[1].t - runner.events[0].t, 0.3, 0.05);
  ASSERT_EQ(link.stops.size(), 1u);
  EXPECT_EQ(link.stops[0].command_ids, std::vector<std::string>{id});
  EXPECT_TRUE(logged(runner.leaf("Reach"), "lost mid-action: " + stale)) << lastLog(runner.leaf("Reach"));
  EXPECT_FALSE(runner.controls().automaticExecution);
  // While stale it cannot start again; once fresh it can.
  runner.tick();
  EXPECT_EQ(runner.leaf("Reach").leaf.cannotExecuteReason, stale);
  link.frame_problems.clear();
  runner.tick();
  EXPECT_TRUE(runner.leaf("Reach").leaf.canExecute);
}

TEST_F(ActionExecution, NoResultWithinTwiceTheNominalDurationPlusTwoSecondsFailsAndStops) {
  TreeRunner runner(
      leaf(R"("type": "HandAction", "name": "Close", "side": "left", "grip": "close", "trajectoryDuration": 1.0)"),
      context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  const std::string id = link.commands[0].command_id;
  link.report(id, CommandStatus::EXECUTING);
  runner.runFor(3.9);  // timeout: 2 x 1.0 s + 2 s
  EXPECT_TRUE(runner.leaf("Close").leaf.isExecuting);
  EXPECT_TRUE(link.stops.empty());
  runner.runUntilStopped(1.0);
  EXPECT_EQ(runner.order(), "start Close | failure Close | halted Close");
  EXPECT_NEAR(runner.events[1].t, 4.0, 0.02);
  ASSERT_EQ(link.stops.size(), 1u);
  EXPECT_EQ(link.stops[0].command_ids, std::vector<std::string>{id});
  EXPECT_TRUE(logged(runner.leaf("Close"), "timed out after 4.0"));
  EXPECT_TRUE(logged(runner.leaf("Close"), "last controller status: executing"));
}

TEST_F(ActionExecution, ACommandTheControllerSaysNothingOfIsSentAgainUnderItsId) {
  TreeRunner runner(
      leaf(R"("type": "HandAction", "name": "Open", "side": "left", "grip": "open", "trajectoryDuration": 1.0)"),
      context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  const std::string id = link.commands[0].command_id;
  runner.runFor(0.9);
  EXPECT_EQ(link.commands.size(), 1u) << "within a second of silence";
  runner.runFor(0.2);
  ASSERT_EQ(link.commands.size(), 2u) << "after a second of silence";
  EXPECT_EQ(link.commands[1].command_id, id) << "the same command: the controller runs an id once";
  EXPECT_TRUE(logged(runner.leaf("Open"), "no status from the controller"));
  link.report(id, CommandStatus::EXECUTING);
  runner.runFor(1.5);
  EXPECT_EQ(link.commands.size(), 2u) << "once heard of, never again";
  link.report(id, CommandStatus::COMPLETED);
  runner.tick();
  EXPECT_EQ(runner.order(), "start Open | success Open | done ");
}

TEST_F(ActionExecution, HaltingTheTreeStopsWhatTheActionCommanded) {
  link.frames["world"] = Eigen::Isometry3d::Identity();
  TreeRunner runner(
      control(
          "Sequence", "Root",
          {R"({"type": "ArmAction", "name": "Tuck", "side": "left", "mode": "jointspace", "preset": "tuck"})",
           R"({"type": "PelvisAction", "name": "Crouch", "executeAfter": "Beginning", "parentFrame": "world", "z": 0.7})"}),
      context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 2u);
  runner.executor().haltAll(runner.now());
  ASSERT_EQ(link.stops.size(), 2u);
  EXPECT_EQ(link.stops[0].command_ids, std::vector<std::string>{link.commands[0].command_id});
  EXPECT_EQ(link.stops[1].command_ids, std::vector<std::string>{link.commands[1].command_id});
  // A finished action has nothing to stop.
  runner.executor().haltAll(runner.now());
  EXPECT_EQ(link.stops.size(), 2u);
}

TEST_F(ActionExecution, ARetryGetsAFreshCommandId) {
  TreeRunner runner(leaf(R"("type": "HandAction", "name": "Open", "side": "left", "grip": "open")"), context);
  runner.controls().automaticExecution = true;
  runner.tick();
  link.report(link.commands[0].command_id, CommandStatus::FAILED, "stuck");
  runner.runUntilStopped(1.0);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 2u);
  EXPECT_NE(link.commands[1].command_id, link.commands[0].command_id);
  EXPECT_TRUE(runner.leaf("Open").leaf.isExecuting);  // the old FAILED status does not answer the new id
}

TEST_F(ActionExecution, RightSidePresetsComeFromTheLeftThroughTheMirrorTable) {
  TreeRunner runner(
      leaf(R"("type": "ArmAction", "name": "Ready", "side": "right", "mode": "jointspace", "preset": "ready")"),
      context);
  runner.tick();
  EXPECT_EQ(runner.leaf("Ready").leaf.cannotExecuteReason,
            "the robot's mirror table has no 7-joint 'arm' group (joint_groups/arm in the executor's "
            "~mirror_table_file), which turns left-side presets into right-side ones");
  robot.mirror_table.joint_signs["arm"] = {1, -1, -1, 1, -1, 1, -1};
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  const auto left = *behavior_nodes_plugins::leftArmPreset("ready");
  const auto& sent = link.commands[0].joint_positions;
  ASSERT_EQ(sent.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i)
    EXPECT_NEAR(sent[i], left[i] * robot.mirror_table.joint_signs["arm"][i] * M_PI / 180.0, 1e-12);
  EXPECT_EQ(link.commands[0].part, BodyPartCommand::RIGHT_ARM);
  EXPECT_EQ(link.commands[0].mode, BodyPartCommand::JOINTSPACE);
}

TEST_F(ActionExecution, AJointListOfTheWrongLengthCannotExecute) {
  TreeRunner runner(leaf(R"("type": "LegAction", "name": "Lift", "side": "left", "mode": "jointspace",
                        "jointAnglesDeg": [0, 0, -60, 90])"),
                    context);
  runner.tick();
  EXPECT_EQ(runner.leaf("Lift").leaf.cannotExecuteReason, "jointAnglesDeg has 4 values; the leg has 6 joints");
}

TEST_F(ActionExecution, ALegActionsNominalTimeCountsTheControllersWeightShift) {
  link.limits->leg_weight_shift_time = 1.5;
  TreeRunner runner(leaf(R"("type": "LegAction", "name": "Lift", "side": "left", "mode": "jointspace",
                        "jointAnglesDeg": [0, 0, -60, 90, -30, 0], "trajectoryDuration": 2.0)"),
                    context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  EXPECT_EQ(link.commands[0].part, BodyPartCommand::LEFT_LEG);
  EXPECT_TRUE(logged(runner.leaf("Lift"), "(nominal 3.50 s)"));
}

TEST_F(ActionExecution, TheScrewPrimitiveSendsTheHelixFromTheCurrentPalmPose) {
  const Eigen::Isometry3d lever = poseFromXyzRpyDeg(1.0, 0.0, 1.0, 0.0, 0.0, 0.0);
  const Eigen::Isometry3d palm = poseFromXyzRpyDeg(0.95, 0.1, 1.0, 0.0, 0.0, 0.0);
  link.frames["door_lever"] = lever;
  link.frames["right_palm_frame"] = palm;
  // The axis: the lever's own x axis, shifted 0.05 m back.
  TreeRunner runner(
      leaf(R"("type": "ScrewPrimitiveAction", "name": "Turn", "side": "right", "objectFrame": "door_lever",
                        "screwAxisPose": [-0.05, 0, 0, 0, 0, 0], "rotationDeg": -60, "maxAngularSpeedDeg": 30,
                        "maxLinearSpeed": 0.5)"),
      context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  const BodyPartCommand& command = link.commands[0];
  EXPECT_EQ(command.mode, BodyPartCommand::TRAJECTORY);
  EXPECT_EQ(command.part, BodyPartCommand::RIGHT_ARM);
  ASSERT_EQ(command.waypoints.size(), command.waypoint_times.size());
  ASSERT_GE(command.waypoints.size(), 12u);
  EXPECT_NEAR(command.waypoint_times.back(), 2.0, 1e-9);  // 60 deg at 30 deg/s
  const Eigen::Isometry3d end = toEigen(command.waypoints.back().pose);
  const Eigen::Isometry3d expected = Eigen::Translation3d(0.95, 0.0, 1.0) *
                                     Eigen::AngleAxisd(-M_PI / 3, Eigen::Vector3d::UnitX()) *
                                     Eigen::Translation3d(-0.95, 0.0, -1.0) * palm;
  EXPECT_TRUE(end.isApprox(expected, 1e-6));
  EXPECT_TRUE(command.hold_pose_in_world);
}

TEST_F(ActionExecution, AGoalWalkPlansFromTheSolesAndSendsWorldFootsteps) {
  link.frames["left_sole_frame"] = poseFromXyzRpyDeg(0.0, 0.1, 0.0, 0, 0, 0);
  link.frames["right_sole_frame"] = poseFromXyzRpyDeg(0.0, -0.1, 0.0, 0, 0, 0);
  link.frames["door_frame"] = poseFromXyzRpyDeg(2.0, 0.0, 0.0, 0, 0, 180);  // facing the robot
  // Stand 0.8 m in front of the door, facing it: world (1.2, 0), heading 0.
  TreeRunner runner(leaf(R"("type": "WalkAction", "name": "Approach", "parentFrame": "door_frame", "mode": "goal",
                        "x": 0.8, "y": 0.0, "yawDeg": 180, "swingDuration": 0.5, "transferDuration": 0.25)"),
                    context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.plans.size(), 1u);
  const auto& plan = link.plans[0];
  ASSERT_EQ(plan.footsteps.size(), 7u);  // 1.2 m in 6 strides of 0.2 m and a squaring step
  const auto& last = plan.footsteps.back().sole_pose;
  EXPECT_EQ(last.header.frame_id, "world");
  EXPECT_NEAR(last.pose.position.x, 1.2, 1e-9);
  EXPECT_DOUBLE_EQ(plan.footsteps[0].swing_duration, 0.5);
  EXPECT_TRUE(logged(runner.leaf("Approach"), "walking 7 steps"));
  // 7 steps of 0.75 s; the controller's corrective steps are its to report (expected_completion).
  EXPECT_TRUE(logged(runner.leaf("Approach"), "(nominal 5.25 s)"));
  link.report(plan.command_id, CommandStatus::COMPLETED);
  runner.runUntilStopped(1.0);
  EXPECT_EQ(runner.order(), "start Approach | success Approach | done ");
}

TEST_F(ActionExecution, AuthoredFootstepsAreResolvedInTheirParentFrame) {
  link.frames["left_sole_frame"] = poseFromXyzRpyDeg(0.5, 0.0, 0.02, 0, 0, 90);
  TreeRunner runner(
      leaf(R"("type": "WalkAction", "name": "Steps", "parentFrame": "left_sole_frame", "mode": "footsteps",
                        "footsteps": [{"side": "right", "x": 0.3, "y": -0.2, "yawDeg": -10},
                                      {"side": "left", "x": 0.3, "y": 0.0, "z": 0.1, "yawDeg": 0}])"),
      context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.plans.size(), 1u);
  const auto& steps = link.plans[0].footsteps;
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].side, behavior_msgs::Footstep::RIGHT);
  EXPECT_EQ(steps[1].side, behavior_msgs::Footstep::LEFT);
  EXPECT_NEAR(steps[0].sole_pose.pose.position.x, 0.7, 1e-9);
  EXPECT_NEAR(steps[0].sole_pose.pose.position.y, 0.3, 1e-9);
  EXPECT_NEAR(steps[1].sole_pose.pose.position.z, 0.12, 1e-9);
  EXPECT_NEAR(behavior_nodes_plugins::headingOf(toEigen(steps[0].sole_pose.pose)), 80.0 * M_PI / 180.0, 1e-9);
}

TEST_F(ActionExecution, AWalkAlreadyAtItsGoalSucceedsAtOnceWithoutSending) {
  link.frames["left_sole_frame"] = poseFromXyzRpyDeg(0.0, 0.1, 0.0, 0, 0, 0);
  link.frames["right_sole_frame"] = poseFromXyzRpyDeg(0.0, -0.1, 0.0, 0, 0, 0);
  link.frames["world"] = Eigen::Isometry3d::Identity();
  TreeRunner runner(leaf(R"("type": "WalkAction", "name": "Stay", "parentFrame": "world", "mode": "goal")"), context);
  runner.controls().automaticExecution = true;
  runner.tick();
  EXPECT_EQ(runner.order(), "start Stay | success Stay | done ");
  EXPECT_TRUE(link.plans.empty());
}

TEST_F(ActionExecution, OrientationPartsKeepTheirPositionAndTurnRelativeToTheParent) {
  link.frames["pelvis"] = poseFromXyzRpyDeg(0.0, 0.0, 1.0, 0, 0, 30);
  link.frames["chest"] = poseFromXyzRpyDeg(0.02, 0.0, 1.3, 0, 0, 30);
  TreeRunner runner(leaf(R"("type": "SpineAction", "name": "Bow", "mode": "taskspace", "parentFrame": "pelvis",
                        "pitchDeg": 20, "orientationToleranceDeg": 4)"),
                    context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  const Eigen::Isometry3d goal = toEigen(link.commands[0].waypoints[0].pose);
  EXPECT_TRUE(goal.translation().isApprox(Eigen::Vector3d(0.02, 0.0, 1.3), 1e-9));
  EXPECT_TRUE(goal.linear().isApprox(poseFromXyzRpyDeg(0, 0, 0, 0, 20, 30).linear(), 1e-9));
  EXPECT_EQ(link.commands[0].part, BodyPartCommand::SPINE);
  EXPECT_DOUBLE_EQ(link.commands[0].orientation_tolerance_deg, 4.0);
}

TEST_F(ActionExecution, AFrameThatDisappearsBeforeTheTriggerBlocksIt) {
  link.frames["door_lever"] = Eigen::Isometry3d::Identity();
  TreeRunner runner(leaf(kReachLever), context);
  runner.tick();
  ASSERT_TRUE(runner.leaf("Reach").leaf.canExecute);
  link.frames.erase("door_lever");  // the object was lost before the operator started the behavior
  runner.controls().automaticExecution = true;
  runner.runUntilStopped(0.5);
  EXPECT_TRUE(link.commands.empty());
  EXPECT_TRUE(runner.events.empty());  // not triggered: canExecute went false first
}

TEST_F(ActionExecution, AWalkWaitsForTheControllersPublishedLimits) {
  link.limits.reset();
  link.frames["world"] = Eigen::Isometry3d::Identity();
  TreeRunner runner(leaf(R"("type": "WalkAction", "name": "Walk", "parentFrame": "world", "mode": "footsteps",
                        "footsteps": [{"side": "left", "x": 0.2, "y": 0.1, "yawDeg": 0}])"),
                    context);
  runner.tick();
  EXPECT_EQ(runner.leaf("Walk").leaf.cannotExecuteReason,
            "the controller has not published its walking limits on /wbc/walking_limits");
  link.limits = walkingLimits();
  runner.tick();
  EXPECT_TRUE(runner.leaf("Walk").leaf.canExecute) << runner.leaf("Walk").leaf.cannotExecuteReason;
}

TEST_F(ActionExecution, TheControllersExpectedCompletionLengthensTheTimeout) {
  TreeRunner runner(
      leaf(R"("type": "HandAction", "name": "Close", "side": "left", "grip": "close", "trajectoryDuration": 1.0)"),
      context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  // Alone, the action would give up 2 x 1 s + 2 s after its start; the controller expects 10 s.
  link.report(link.commands[0].command_id, CommandStatus::EXECUTING, "", 0.0, 0.0, 10.0);
  runner.runFor(6.0);
  EXPECT_TRUE(runner.leaf("Close").leaf.isExecuting);
  runner.runUntilStopped(30.0);
  EXPECT_EQ(runner.order(), "start Close | failure Close | halted Close");
  EXPECT_GT(runner.now(), 2 * 10.0 + 2.0 - 0.1);
  EXPECT_LT(runner.now(), 2 * 10.0 + 2.0 + 0.1);
  EXPECT_TRUE(logged(runner.leaf("Close"), "(expected 10.00 s, limit 22.00 s)")) << lastLog(runner.leaf("Close"));
}

TEST_F(ActionExecution, ExecutorLogLinesReachTheInjectedLogSinkNamedAfterTheNode) {
  TreeRunner runner(leaf(R"("type": "HandAction", "name": "Close", "side": "left", "grip": "close")"), context);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_FALSE(robot.log.lines.empty());
  EXPECT_EQ(robot.log.lines.back().node, "Close");
  EXPECT_EQ(robot.log.lines.back().text, lastLog(runner.leaf("Close")));
}

TEST_F(ActionExecution, TwoRobotsInOneProcessDoNotShareState) {
  // No process-wide link: each tree commands the robot it was given.
  FakeRobot other;
  other.link.limits = walkingLimits();
  TreeRunner first(leaf(R"("type": "HandAction", "name": "Close", "side": "left", "grip": "close")"), context);
  TreeRunner second(leaf(R"("type": "HandAction", "name": "Open", "side": "left", "grip": "open")"), &other.context);
  first.controls().automaticExecution = true;
  second.controls().automaticExecution = true;
  first.tick();
  second.tick();
  ASSERT_EQ(link.commands.size(), 1u);
  ASSERT_EQ(other.link.commands.size(), 1u);
  EXPECT_NE(link.commands[0].command_id.find("Close"), std::string::npos);
  EXPECT_NE(other.link.commands[0].command_id.find("Open"), std::string::npos);
}
