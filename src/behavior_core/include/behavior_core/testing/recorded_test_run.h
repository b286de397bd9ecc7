#pragma once
// For rostests of recording and replay (behavior_core, rviz_behavior_panel): records a short run
// with `executor.launch record:=true` on the running master and returns the closed bag. The run: a
// Sequence of two Waits ("One" 0.5 s, "Two" 0.3 s); half a second in, operator "alice" sets One's
// duration to 0.2 (the edit a replay must show before and after), then runs the tree automatically
// to its end. Meanwhile a stand-in robot publishes /tf (world -> test_frame) and a 320x180 camera
// image on /head_camera/color/image_raw at 30 Hz, so the bag holds them as a real run would.

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include <ros/ros.h>

#include <nlohmann/json.hpp>

#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include "behavior_core/definition_fields.h"
#include "behavior_core/plugin_node_type_registry.h"
#include "behavior_core/ros/graph_queries.h"
#include "behavior_core/ros/operator_replica.h"
#include "behavior_core/testing/child_process.h"

namespace behavior_core::testing {

// Spins until done() or timeout_s; the value of done() then.
template <class Done>
bool spinFor(Done done, double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline && !done()) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

// The recorded run's "duration" of the node named name in a replica's tree; -1 when it has none.
inline double durationOf(const BehaviorTree& tree, const std::string& name) {
  const NodeState* node = tree.findByName(name);
  if (node == nullptr) return -1.0;
  return nlohmann::ordered_json::parse(fieldsToJson(node->definition())).value("duration", -1.0);
}

// Records the run into dir (created; the behaviors root goes there too) with the executor named
// /node_name; returns the bag's path, or "" with what went wrong in error.
inline std::string recordTestRun(const std::string& node_name, const std::filesystem::path& dir, std::string& error) {
  namespace fs = std::filesystem;
  auto fail = [&error](const std::string& why) {
    error = why;
    return std::string();
  };
  fs::create_directories(dir / "behaviors");
  std::ofstream(dir / "behaviors" / "Test.json") << R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Wait", "name": "One", "duration": 0.5},
  {"type": "Wait", "name": "Two", "duration": 0.3}]})";
  const fs::path record_dir = dir / "recordings";
  ros::NodeHandle handle;
  ros::Publisher tf = handle.advertise<tf2_msgs::TFMessage>("/tf", 10);
  ros::Publisher camera = handle.advertise<sensor_msgs::Image>("/head_camera/color/image_raw", 2);
  ros::WallTimer robot = handle.createWallTimer(ros::WallDuration(1.0 / 30.0), [&](const ros::WallTimerEvent&) {
    tf2_msgs::TFMessage transforms;
    transforms.transforms.resize(1);
    transforms.transforms[0].header.stamp = ros::Time::now();
    transforms.transforms[0].header.frame_id = "world";
    transforms.transforms[0].child_frame_id = "test_frame";
    transforms.transforms[0].transform.rotation.w = 1.0;
    tf.publish(transforms);
    sensor_msgs::Image image;
    image.header.stamp = ros::Time::now();
    image.width = 320;
    image.height = 180;
    image.encoding = "rgb8";
    image.step = 3 * 320;
    image.data.assign(image.step * image.height, 100);
    camera.publish(image);
  });
  PluginNodeTypeRegistry registry;
  {
    ChildProcess launch({"roslaunch", "behavior_core", "executor.launch", "node_name:=" + node_name,
                         "behaviors_dir:=" + (dir / "behaviors").string(), "behavior:=Test.json", "record:=true",
                         "record_dir:=" + record_dir.string()});
    const std::string executor = "/" + node_name;
    // The bag's subscriptions (the camera it records is the last of them); then alice's request for
    // every payload, like the recorder's own watching replica's, is answered into the bag.
    if (!spinFor([&] { return subscribes(executor + "_recorder", "/head_camera/recorded/image"); }, 30.0))
      return fail("the recorder never subscribed to what it records");
    OperatorReplica alice(handle, executor, registry, "alice");
    if (!alice.waitForSync(30.0)) return fail("no tree from " + executor);
    spinFor([] { return false; }, 0.5);  // half a second recorded before the edit
    auto& tree = alice.replica().tree();
    if (!alice.setField(tree.findByName("One")->id(), "duration", "0.2").empty() || !alice.waitForApplied(3.0).empty())
      return fail("alice's edit was not applied");
    if (!alice.setRootField(sync::RootField::AutomaticExecution, "true").empty() || !alice.waitForApplied(3.0).empty())
      return fail("automatic execution was not applied");
    if (!spinFor([&] { return tree.controls().nextExecutionIndex >= 2; }, 10.0)) return fail("the run did not finish");
    spinFor([] { return false; }, 0.5);  // and after the run
    launch.stop(SIGINT);                 // roslaunch stops the recorder, which closes the bag
  }
  for (const auto& entry : fs::directory_iterator(record_dir))
    if (entry.path().extension() == ".bag") return entry.path().string();
  return fail("no closed bag in " + record_dir.string());
}

}  // namespace behavior_core::testing
