// The ROS RobotLink (behavior_core/ros/ros_robot_link.h) against a real master, injected into the
// action executors as their RobotContext: a frame from tf2_ros' static_transform_publisher
// (ros_robot_link.test), commands on the controller's topics, status mapped to success, halt to a
// stop, the controller's latched walking limits. This test stands in for the controller.
#include <ros/ros.h>

#include <chrono>
#include <functional>
#include <thread>

#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_broadcaster.h>

#include <behavior_core/behavior_scene.h>
#include <behavior_core/offline_robot.h>
#include <behavior_core/preview_robot_link.h>
#include <behavior_core/ros/ros_robot_link.h>

#include "behavior_nodes_plugins/pose_math.h"
#include "tree_runner.h"

using namespace behavior_nodes_plugins;
using namespace behavior_nodes_plugins::test_support;
using behavior_core::CommandTopic;
using behavior_core::RobotLink;
using behavior_msgs::BodyPartCommand;
using behavior_msgs::CommandStatus;

namespace {

// Spins until condition holds or timeout_s of wall time pass.
bool waitFor(const std::function<bool()>& condition, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    ros::spinOnce();
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// The static publisher's transform (ros_robot_link.test): world -> door_lever.
const Eigen::Isometry3d kLever = poseFromXyzRpyDeg(1.0, -0.5, 0.9, 0.0, 0.0, radiansToDegrees(0.5));

const char* kReach = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "ArmAction", "name": "Reach", "side": "left", "mode": "taskspace", "parentFrame": "door_lever",
   "x": -0.1, "y": 0.0, "z": 0.05, "pitchDeg": 90.0, "trajectoryDuration": 10.0}]})";

struct ControllerStandIn {
  explicit ControllerStandIn(const std::string& ns = "/wbc") {
    command_subscriber =
        handle.subscribe<BodyPartCommand>(ns + "/body_part_command", 10,
                                          boost::function<void(const BodyPartCommand::ConstPtr&)>(
                                              [this](const BodyPartCommand::ConstPtr& m) { commands.push_back(*m); }));
    stop_subscriber = handle.subscribe<behavior_msgs::WbcStop>(
        ns + "/stop", 10,
        boost::function<void(const behavior_msgs::WbcStop::ConstPtr&)>(
            [this](const behavior_msgs::WbcStop::ConstPtr& m) { stops.push_back(*m); }));
    status_publisher = handle.advertise<CommandStatus>(ns + "/command_status", 10);
  }
  ros::NodeHandle handle;
  std::vector<BodyPartCommand> commands;
  std::vector<behavior_msgs::WbcStop> stops;
  ros::Subscriber command_subscriber, stop_subscriber;
  ros::Publisher status_publisher;

  bool connectedTo(RobotLink& link) {
    return link.controllerListening(CommandTopic::BodyPartCommand) && status_publisher.getNumSubscribers() > 0 &&
           stop_subscriber.getNumPublishers() > 0;
  }
  void report(const std::string& id, std::uint8_t status) {
    CommandStatus message;
    message.header.stamp = ros::Time::now();
    message.command_id = id;
    message.status = status;
    status_publisher.publish(message);
  }
};

// The executor node's world, built the way it builds it.
class RosRobotLinkTest : public ::testing::Test {
 protected:
  ros::NodeHandle handle;
  std::unique_ptr<RobotLink> owned = behavior_core::makeRosRobotLink(handle);
  RobotLink& link = *owned;
  behavior_core::EmptyScene scene;
  behavior_core::MirrorTable table;
  behavior_core::DiscardingLogSink log;
  behavior_core::RobotContext robot{link, scene, table, log};
};

}  // namespace

TEST_F(RosRobotLinkTest, ResolvesAFrameFromAStaticTransformPublisher) {
  ASSERT_TRUE(waitFor([&] { return link.hasFrame("door_lever"); }, 20.0)) << "no door_lever in tf";
  Eigen::Isometry3d pose;
  std::string error;
  ASSERT_TRUE(link.lookupPose("door_lever", pose, error)) << error;
  EXPECT_TRUE(pose.isApprox(kLever, 1e-6)) << pose.matrix();
  EXPECT_TRUE(link.hasFrame("world"));
  ASSERT_TRUE(link.lookupPose("world", pose, error)) << error;
  EXPECT_TRUE(pose.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_FALSE(link.hasFrame("no_such_frame"));
  EXPECT_FALSE(link.lookupPose("no_such_frame", pose, error));
  EXPECT_NE(error.find("no_such_frame"), std::string::npos) << error;
}

TEST_F(RosRobotLinkTest, AnArmActionIsSentOnTheTopicAndCompletedStatusSucceeds) {
  ControllerStandIn controller;
  ASSERT_TRUE(waitFor([&] { return controller.connectedTo(link) && link.hasFrame("door_lever"); }, 20.0));
  TreeRunner runner(kReach, &robot);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_TRUE(runner.leaf("Reach").leaf.isExecuting) << runner.leaf("Reach").leaf.cannotExecuteReason;
  ASSERT_TRUE(waitFor([&] { return !controller.commands.empty(); }, 10.0));
  const BodyPartCommand& command = controller.commands[0];
  EXPECT_EQ(command.part, BodyPartCommand::LEFT_ARM);
  ASSERT_EQ(command.waypoints.size(), 1u);
  EXPECT_EQ(command.waypoints[0].header.frame_id, "world");
  Eigen::Isometry3d goal;
  tf2::fromMsg(command.waypoints[0].pose, goal);
  EXPECT_TRUE(goal.isApprox(kLever * poseFromXyzRpyDeg(-0.1, 0.0, 0.05, 0.0, 90.0, 0.0), 1e-6));

  controller.report(command.command_id, CommandStatus::EXECUTING);
  controller.report(command.command_id, CommandStatus::COMPLETED);
  EXPECT_TRUE(waitFor(
      [&] {
        runner.tick();
        return !runner.leaf("Reach").leaf.isExecuting;
      },
      10.0));
  EXPECT_EQ(runner.order(), "start Reach | success Reach | done ");
}

TEST_F(RosRobotLinkTest, HaltingPublishesAStopForTheCommand) {
  ControllerStandIn controller;
  ASSERT_TRUE(waitFor([&] { return controller.connectedTo(link) && link.hasFrame("door_lever"); }, 20.0));
  TreeRunner runner(kReach, &robot);
  runner.controls().automaticExecution = true;
  runner.tick();
  ASSERT_TRUE(waitFor([&] { return !controller.commands.empty(); }, 10.0));
  runner.executor().haltAll(runner.now());
  ASSERT_TRUE(waitFor([&] { return !controller.stops.empty(); }, 10.0));
  EXPECT_EQ(controller.stops[0].command_ids, std::vector<std::string>{controller.commands[0].command_id});
}

TEST_F(RosRobotLinkTest, TheControllersLatchedWalkingLimitsArriveAndNothingElseStandsForThem) {
  EXPECT_FALSE(link.walkingLimits().has_value());  // no defaults of its own
  behavior_msgs::WalkingLimits limits;
  limits.max_step_length = 0.45;
  limits.planned_step_length = 0.3;
  limits.max_step_yaw_deg = 35.0;
  limits.default_swing_duration = 0.7;
  ros::Publisher publisher = handle.advertise<behavior_msgs::WalkingLimits>("/wbc/walking_limits", 1, true);
  publisher.publish(limits);
  ASSERT_TRUE(waitFor([&] { return link.walkingLimits().has_value(); }, 10.0)) << "no limits on /wbc/walking_limits";
  EXPECT_DOUBLE_EQ(link.walkingLimits()->max_step_length, 0.45);
  EXPECT_DOUBLE_EQ(link.walkingLimits()->planned_step_length, 0.3);
  EXPECT_DOUBLE_EQ(link.walkingLimits()->max_step_yaw_deg, 35.0);
}

// A perception node publishing a frame at 20 Hz, then dying: tf2 keeps the last transform for
// ever, so the link must say the frame is stale rather than hand out the old pose as fresh.
TEST_F(RosRobotLinkTest, AFrameWhosePublisherStopsBecomesStaleAndAStaticOneNeverDoes) {
  tf2_ros::TransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped moving = tf2::eigenToTransform(kLever);
  moving.header.frame_id = "world";
  moving.child_frame_id = "perceived_target";
  auto publish = [&] {
    moving.header.stamp = ros::Time::now();
    broadcaster.sendTransform(moving);
  };
  ASSERT_TRUE(waitFor(
      [&] {
        publish();
        return link.frameProblem("perceived_target").empty();
      },
      20.0))
      << link.frameProblem("perceived_target");
  Eigen::Isometry3d pose;
  std::string error;
  ASSERT_TRUE(link.lookupPose("perceived_target", pose, error)) << error;
  const auto stopped = std::chrono::steady_clock::now();
  ASSERT_TRUE(waitFor([&] { return !link.frameProblem("perceived_target").empty(); }, 5.0));
  const double detected = std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
  EXPECT_NEAR(detected, behavior_core::kDefaultMaxFrameAge, 0.3);
  const std::string problem = link.frameProblem("perceived_target");
  EXPECT_NE(problem.find("frame 'perceived_target' is stale: its newest transform to 'world' is"), std::string::npos)
      << problem;
  EXPECT_NE(problem.find("(limit 1.0 s)"), std::string::npos) << problem;
  EXPECT_FALSE(link.lookupPose("perceived_target", pose, error));
  EXPECT_NE(error.find("stale"), std::string::npos) << error;
  // The static publisher's lever, published once long ago, is as good as ever.
  EXPECT_EQ(link.frameProblem("door_lever"), "");
  ASSERT_TRUE(link.lookupPose("door_lever", pose, error)) << error;
  // A publisher that comes back makes it fresh again.
  ASSERT_TRUE(waitFor(
      [&] {
        publish();
        return link.frameProblem("perceived_target").empty();
      },
      5.0));
}

// The executor's preview: a second link on the preview controller's namespace, sharing the tf
// buffer, that resolves a robot frame to the ghost's (preview/<frame>) where the ghost has it;
// PreviewRobotLink hands the executors one or the other.
TEST_F(RosRobotLinkTest, APreviewLinkCommandsThePreviewAndResolvesTheGhostsFramesFirst) {
  behavior_core::RobotLinkNames names;
  names.controller_namespace = "/preview/wbc";
  names.robot_frame_prefix = "preview/";
  std::shared_ptr<behavior_core::TfFrames> frames = behavior_core::makeTfFrames();
  std::unique_ptr<RobotLink> robot_link = behavior_core::makeRosRobotLink(handle, 1.0, {}, frames);
  std::unique_ptr<RobotLink> preview_link = behavior_core::makeRosRobotLink(handle, 1.0, names, frames);
  behavior_core::PreviewRobotLink switched(*robot_link, *preview_link);
  ControllerStandIn robot_controller, preview_controller("/preview/wbc");
  EXPECT_EQ(preview_link->commandTopicName(CommandTopic::Footsteps), "/preview/wbc/footsteps");
  EXPECT_EQ(switched.commandTopicName(CommandTopic::BodyPartCommand), "/wbc/body_part_command");

  // The ghost's lever lies 0.5 m beside the robot's static one.
  tf2_ros::TransformBroadcaster broadcaster;
  const Eigen::Isometry3d ghost_lever = Eigen::Translation3d(0.0, 0.5, 0.0) * kLever;
  geometry_msgs::TransformStamped ghost = tf2::eigenToTransform(ghost_lever);
  ghost.header.frame_id = "world";
  ghost.child_frame_id = "preview/door_lever";
  ASSERT_TRUE(waitFor(
      [&] {
        ghost.header.stamp = ros::Time::now();
        broadcaster.sendTransform(ghost);
        return preview_link->hasFrame("preview/door_lever") && robot_link->hasFrame("door_lever") &&
               preview_controller.connectedTo(*preview_link) && robot_controller.connectedTo(*robot_link);
      },
      20.0));
  Eigen::Isometry3d pose;
  std::string error;
  ASSERT_TRUE(preview_link->lookupPose("door_lever", pose, error)) << error;
  EXPECT_TRUE(pose.isApprox(ghost_lever, 1e-6)) << pose.matrix();
  ASSERT_TRUE(robot_link->lookupPose("door_lever", pose, error)) << error;
  EXPECT_TRUE(pose.isApprox(kLever, 1e-6)) << pose.matrix();
  // A frame the ghost does not have is the world's, the same for both.
  EXPECT_TRUE(preview_link->hasFrame("world"));
  EXPECT_FALSE(preview_link->hasFrame("no_such_frame"));

  BodyPartCommand command;
  command.command_id = "to_robot";
  switched.send(command);
  switched.setPreviewing(true);
  EXPECT_EQ(switched.commandTopicName(CommandTopic::BodyPartCommand), "/preview/wbc/body_part_command");
  ASSERT_TRUE(switched.lookupPose("door_lever", pose, error)) << error;
  EXPECT_TRUE(pose.isApprox(ghost_lever, 1e-6));
  command.command_id = "to_preview";
  switched.send(command);
  ASSERT_TRUE(
      waitFor([&] { return !robot_controller.commands.empty() && !preview_controller.commands.empty(); }, 10.0));
  EXPECT_EQ(robot_controller.commands.size(), 1u);
  EXPECT_EQ(robot_controller.commands[0].command_id, "to_robot");
  EXPECT_EQ(preview_controller.commands.size(), 1u);
  EXPECT_EQ(preview_controller.commands[0].command_id, "to_preview");
  preview_controller.report("to_preview", CommandStatus::COMPLETED);
  ASSERT_TRUE(waitFor([&] { return switched.latestStatus("to_preview").has_value(); }, 10.0));
  EXPECT_FALSE(robot_link->latestStatus("to_preview").has_value());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_ros_robot_link");
  ros::NodeHandle handle;  // keeps the node up across tests
  return RUN_ALL_TESTS();
}
