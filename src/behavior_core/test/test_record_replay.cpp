// Recording and replay on a real master: executor.launch record:=true records a run with an edit
// and an automatic run (recorded_test_run.h); behavior_cli replay plays the bag back read-only: the replayed tree at a
// time is the recorded one (a field before and after the edit), step and pause work, edits of the
// replay are refused, and bad bags give errors naming the file and the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <behavior_msgs/ReplayControl.h>
#include <behavior_msgs/ReplayStatus.h>

#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>
#include <behavior_core/testing/recorded_test_run.h>

#include "ros_test_support.h"

using namespace behavior_core;
using namespace behavior_core::test_support;
namespace fs = std::filesystem;
using Control = behavior_msgs::ReplayControl;

namespace {

double durationOf(OperatorReplica& replica, const std::string& name) {
  return behavior_core::testing::durationOf(replica.replica().tree(), name);
}

Control::Response control(std::uint8_t action, double value = 0.0) {
  Control service;
  service.request.action = action;
  service.request.time = value;
  service.request.rate = value;
  ros::ServiceClient client = ros::NodeHandle().serviceClient<Control>("/replay_test/control");
  EXPECT_TRUE(client.waitForExistence(ros::Duration(10.0)));
  EXPECT_TRUE(client.call(service));
  return service.response;
}

std::string cli(const std::string& arguments, int& status) {
  std::string output;
  status = runCommand("rosrun behavior_core behavior_cli " + arguments, output);
  return output;
}

}  // namespace

TEST(RecordReplay, ARecordedRunPlaysBackReadOnlyOnATimeline) {
  const fs::path dir = fs::temp_directory_path() / ("record_replay_" + std::to_string(::getpid()));
  std::string error;
  const fs::path bag = behavior_core::testing::recordTestRun("rec_executor", dir, error);
  ASSERT_FALSE(bag.empty()) << error;
  EXPECT_NE(bag.filename().string().find("behavior_"), std::string::npos);
  ros::NodeHandle handle;
  PluginNodeTypeRegistry registry;
  {
    // The camera is in the bag downsampled: about 2 Hz, every second pixel; the full stream is not.
    rosbag::Bag recorded(bag.string(), rosbag::bagmode::Read);
    rosbag::View everything(recorded);
    const double seconds = (everything.getEndTime() - everything.getBeginTime()).toSec();
    std::size_t images = 0, transforms = 0, full_images = 0;
    for (const rosbag::MessageInstance& message : everything) {
      if (message.getTopic() == "/head_camera/color/image_raw") ++full_images;
      if (message.getTopic() == "/tf") ++transforms;
      if (message.getTopic() != "/head_camera/recorded/image") continue;
      auto image = message.instantiate<sensor_msgs::Image>();
      ASSERT_TRUE(image);
      EXPECT_EQ(image->width, 160u);
      EXPECT_EQ(image->height, 90u);
      EXPECT_EQ(image->data.size(), 160u * 90u * 3u);
      ++images;
    }
    EXPECT_GE(images, 1u);
    EXPECT_LE(images, static_cast<std::size_t>(seconds * 2.0) + 2) << seconds << " s";
    EXPECT_EQ(full_images, 0u);
    EXPECT_GT(transforms, 10u);
  }

  ChildProcess player(
      {"rosrun", "behavior_core", "behavior_cli", "replay", bag.string(), "--paused", "--ns", "/replay_test"});
  OperatorReplica viewer(handle, "/replay_test/rec_executor", registry, "viewer");
  ASSERT_TRUE(viewer.waitForSync(20.0));
  behavior_msgs::ReplayStatus status;
  ros::Subscriber status_subscriber = handle.subscribe<behavior_msgs::ReplayStatus>(
      "/replay_test/status", 1, [&](const behavior_msgs::ReplayStatus::ConstPtr& message) { status = *message; });
  ASSERT_TRUE(spinUntil([&] { return status.duration > 1.0; }, 20.0)) << status.duration;
  EXPECT_EQ(status.bag, bag.string());
  EXPECT_EQ(status.executor, "/rec_executor");
  EXPECT_FALSE(status.playing);
  EXPECT_GE(status.tree_changes, 3u);

  // At the start: the value before the edit; at the end: after it, and the run done.
  EXPECT_TRUE(spinUntil([&] { return durationOf(viewer, "One") == 0.5; }, 5.0)) << durationOf(viewer, "One");
  Control::Response answer = control(Control::Request::SEEK, status.duration);
  ASSERT_TRUE(answer.success) << answer.message;
  EXPECT_TRUE(spinUntil([&] { return durationOf(viewer, "One") == 0.2; }, 5.0)) << durationOf(viewer, "One");
  EXPECT_TRUE(spinUntil([&] { return viewer.replica().tree().controls().nextExecutionIndex >= 2; }, 5.0));
  // Back to the start: the replica follows the replay back in time.
  ASSERT_TRUE(control(Control::Request::SEEK, 0.0).success);
  EXPECT_TRUE(spinUntil([&] { return durationOf(viewer, "One") == 0.5; }, 5.0)) << durationOf(viewer, "One");

  // Steps go from one tree-state change to the next, paused; the edit shows at one of them.
  double last_time = -1.0;
  std::uint32_t last_index = 0;
  bool edit_seen = false;
  for (int step = 0; step < 200 && !edit_seen; ++step) {
    answer = control(Control::Request::STEP);
    ASSERT_TRUE(answer.success) << answer.message;
    EXPECT_FALSE(answer.status.playing);
    EXPECT_GT(answer.status.time, last_time);
    if (step > 0) EXPECT_EQ(answer.status.tree_change_index, last_index + 1);
    last_time = answer.status.time;
    last_index = answer.status.tree_change_index;
    edit_seen = spinUntil([&] { return durationOf(viewer, "One") == 0.2; }, 0.3);
  }
  EXPECT_TRUE(edit_seen);
  EXPECT_LT(last_time, status.duration);

  // Play moves the time on, and the robot's recorded frames come back under the replay namespace,
  // restamped now (the live /tf is untouched); pause holds the time.
  bool replayed_frame = false, live_frame = false;
  ros::Subscriber replay_tf =
      handle.subscribe<tf2_msgs::TFMessage>("/replay_test/tf", 10, [&](const tf2_msgs::TFMessage::ConstPtr& message) {
        for (const auto& transform : message->transforms)
          replayed_frame = replayed_frame || (transform.child_frame_id == "test_frame" &&
                                              std::abs((transform.header.stamp - ros::Time::now()).toSec()) < 5.0);
      });
  ros::Subscriber live_tf = handle.subscribe<tf2_msgs::TFMessage>(
      "/tf", 10, [&](const tf2_msgs::TFMessage::ConstPtr&) { live_frame = true; });
  ASSERT_TRUE(control(Control::Request::SEEK, 0.0).success);
  ASSERT_TRUE(control(Control::Request::PLAY).success);
  EXPECT_TRUE(spinUntil([&] { return status.playing && status.time > 0.3; }, 5.0)) << status.time;
  EXPECT_TRUE(spinUntil([&] { return replayed_frame; }, 5.0));
  EXPECT_FALSE(live_frame);
  answer = control(Control::Request::PAUSE);
  ASSERT_TRUE(answer.success);
  const double paused_at = answer.status.time;
  EXPECT_GT(paused_at, 0.3);
  ASSERT_TRUE(spinUntil([&] { return !status.playing && status.time == paused_at; }, 2.0));  // older ones drained
  EXPECT_FALSE(spinUntil([&] { return status.time != paused_at || status.playing; }, 0.5));

  // A seek outside the recording is refused, naming the bag and the range.
  answer = control(Control::Request::SEEK, status.duration + 100.0);
  EXPECT_FALSE(answer.success);
  EXPECT_NE(answer.message.find("outside the recording"), std::string::npos) << answer.message;
  EXPECT_NE(answer.message.find(bag.string()), std::string::npos) << answer.message;

  // Read-only: field writes, structural edits and the CLI are refused saying why.
  NodeState* two = viewer.replica().tree().findByName("Two");
  ASSERT_NE(two, nullptr);
  ASSERT_EQ(viewer.setField(two->id(), "duration", "9.0"), "");
  auto reasons = viewer.waitForApplied(5.0);
  ASSERT_FALSE(reasons.empty());
  EXPECT_NE(reasons[0].find("read-only"), std::string::npos) << reasons[0];
  std::string message;
  EXPECT_FALSE(viewer.remove(two->id(), message));
  EXPECT_NE(message.find("read-only"), std::string::npos) << message;
  int exit_status = 0;
  std::string output = cli("--executor /replay_test/rec_executor set Two duration 9.0", exit_status);
  EXPECT_EQ(exit_status, 1) << output;
  EXPECT_NE(output.find("read-only"), std::string::npos) << output;
  output = cli("replay-control --ns /replay_test seek -5", exit_status);
  EXPECT_EQ(exit_status, 1) << output;
  EXPECT_NE(output.find("outside the recording"), std::string::npos) << output;
  fs::remove_all(dir);
}

TEST(RecordReplay, BadBagsAreRefusedNamingTheFileAndTheProblem) {
  const fs::path dir = fs::temp_directory_path() / ("bad_bags_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int status = 0;
  const std::string missing = (dir / "missing.bag").string();
  std::string output = cli("replay " + missing, status);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find(missing + ": no such bag file"), std::string::npos) << output;

  const std::string corrupt = (dir / "corrupt.bag").string();
  std::ofstream(corrupt) << "#ROSBAG V2.0\nthis is not a bag at all";
  output = cli("replay " + corrupt, status);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find(corrupt + ": not a readable bag"), std::string::npos) << output;

  const std::string no_tree = (dir / "no_tree.bag").string();
  {
    rosbag::Bag bag(no_tree, rosbag::bagmode::Write);
    std_msgs::String text;
    text.data = "hello";
    bag.write("/chatter", ros::Time(1.0), text);
  }
  output = cli("replay " + no_tree, status);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find(no_tree + ": holds no tree state"), std::string::npos) << output;
  EXPECT_NE(output.find("/chatter"), std::string::npos) << output;
  fs::remove_all(dir);
}
