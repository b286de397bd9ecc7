#pragma once
// The scene rostest's world: a tree of test node types with the scene's field names, a door and
// its handle as static tf frames, a real executor and a real rviz (MarkerArray and
// InteractiveMarkers displays, the panel with its test hook) under Xvfb, and what the test reads
// back: the markers as the display holds them and the gizmos' latched state.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <set>
#include <memory>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <ros/ros.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>
#include <visualization_msgs/InteractiveMarkerInit.h>
#include <visualization_msgs/MarkerArray.h>

#include <behavior_core/definition_fields.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>
#include <behavior_core/testing/child_process.h>

#include "panel_driver.h"
#include "rviz_behavior_panel/subtree_json.h"

namespace scene_testing {

using namespace behavior_core;
using behavior_core::testing::ChildProcess;
using nlohmann::json;
using panel_testing::PanelDriver;
using panel_testing::spinUntil;
using visualization_msgs::Marker;
namespace fs = std::filesystem;

constexpr const char* kExecutor = "/scene_test_executor";
constexpr const char* kMarkers = "/scene_test/markers";
constexpr const char* kGizmo = "/scene_test/gizmo";

constexpr const char* kBehavior = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "panel_test_nodes/Walk", "name": "Approach", "parentFrame": "door", "footsteps": [
    {"side": "left", "x": -1.2, "y": 0.1, "z": 0, "yawDeg": 0}, {"side": "right", "x": -0.9, "y": -0.1, "z": 0, "yawDeg": 0},
    {"side": "left", "x": -0.6, "y": 0.1, "z": 0, "yawDeg": 10}, {"side": "right", "x": -0.6, "y": -0.15, "z": 0, "yawDeg": 10}]},
  {"type": "Sequence", "name": "Grasp right", "children": [
    {"type": "panel_test_nodes/HandPose", "name": "Reach right handle", "side": "right", "parentFrame": "door",
     "x": -0.25, "y": -0.35, "z": 1.0, "rollDeg": 0, "pitchDeg": 0, "yawDeg": 0, "duration": 4.0},
    {"type": "panel_test_nodes/Screw", "name": "Turn right handle", "side": "right", "objectFrame": "handle",
     "executeAfter": "Reach right handle", "screwAxisPose": [0, 0, 0, 0, 0, 0], "translation": 0.05, "rotationDeg": -60}]},
  {"type": "panel_test_nodes/Shape", "name": "Door ajar?", "side": "left", "parentFrame": "door", "x": 0.3, "y": 0.2,
   "z": 1.0, "rollDeg": 0, "pitchDeg": 90, "yawDeg": 0, "shape": "capsule", "radius": 0.08, "length": 0.4, "duration": 0.2},
  {"type": "Wait", "name": "Settle", "duration": 0.2}]})";

std::string rvizConfig() {
  return std::string("Panels:\n  - Class: rviz_behavior_panel/BehaviorTree\n    Name: Scene panel\n    Executor: ") +
         kExecutor + "\n    Marker Topic: " + kMarkers + "\n    Gizmo Topic: " + kGizmo +
         "\nVisualization Manager:\n  Class: \"\"\n  Displays:\n"
         "    - Class: rviz/Grid\n      Name: Grid\n      Enabled: true\n"
         "    - Class: rviz/MarkerArray\n      Name: Behavior markers\n      Enabled: true\n      Marker Topic: " +
         kMarkers +
         "\n"
         "    - Class: rviz/InteractiveMarkers\n      Name: Gizmo\n      Enabled: true\n      Update Topic: " +
         kGizmo +
         "/update\n"
         "      Show Descriptions: true\n"
         // The gizmo's controls show only while the Interact tool is active.
         "  Tools:\n    - Class: rviz/Interact\n      Hide Inactive Objects: true\n    - Class: rviz/MoveCamera\n"
         "  Global Options:\n    Fixed Frame: world\n    Background Color: 48; 48; 48\n"
         "  Views:\n    Current:\n      Class: rviz/Orbit\n      Distance: 3.2\n"
         "      Focal Point: {X: 1.0, Y: -0.1, Z: 0.5}\n      Pitch: 0.5\n      Yaw: 3.8\n"
         "Window Geometry:\n  Height: 1000\n  Width: 1600\n";
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double x, double y,
                                          double z) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.translation.z = z;
  t.transform.rotation.w = 1.0;
  return t;
}

class SceneInRviz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle private_handle("~");
    artifacts_ = private_handle.param<std::string>("artifacts", "/tmp/rviz_behavior_panel_screenshots");
    fs::create_directories(artifacts_);
    behaviors_ = fs::temp_directory_path() / ("scene_rostest_" + std::to_string(::getpid()));
    fs::create_directories(behaviors_);
    std::ofstream(behaviors_ / "Scene.json") << kBehavior;
    std::ofstream(behaviors_ / "scene_test.rviz") << rvizConfig();

    for (int number = 97; number < 200; ++number) {
      if (fs::exists("/tmp/.X" + std::to_string(number) + "-lock")) continue;
      display_ = ":" + std::to_string(number);
      xvfb_ = std::make_unique<ChildProcess>(
          std::vector<std::string>{"Xvfb", display_, "-screen", "0", "1600x1000x24", "-nolisten", "tcp"});
      if (spinUntil([&] { return fs::exists("/tmp/.X11-unix/X" + std::to_string(number)); }, 10.0)) break;
      xvfb_.reset();
      display_.clear();
    }
    // The door stands 1.5 m ahead of the world origin; its handle 35 cm right of the door frame, 1 m up.
    tf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
    tf_->sendTransform({transform("world", "door", 1.5, 0, 0), transform("door", "handle", 0, -0.35, 1.0)});

    executor_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        "rosrun", "behavior_core", "behavior_executor", std::string("__name:=") + (kExecutor + 1),
        "_behaviors_dir:=" + behaviors_.string(), "_behavior:=Scene.json"});
    rviz_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"rviz", "-d", (behaviors_ / "scene_test.rviz").string(), "__name:=scene_test_rviz"},
        std::vector<std::string>{"DISPLAY=" + display_, "LIBGL_ALWAYS_SOFTWARE=1", "BEHAVIOR_PANEL_TEST_HOOKS=1"});
    handle_ = std::make_unique<ros::NodeHandle>();
    registry_ = std::make_unique<PluginNodeTypeRegistry>();
    robot_ = std::make_unique<OperatorReplica>(*handle_, kExecutor, *registry_);
    panel_ = std::make_unique<PanelDriver>("scene_panel");
    markers_ = handle_->subscribe(kMarkers, 50, &SceneInRviz::onMarkers);
    gizmo_ = handle_->subscribe(std::string(kGizmo) + "/update_full", 5, &SceneInRviz::onGizmo);
    feedback_ =
        handle_->advertise<visualization_msgs::InteractiveMarkerFeedback>(std::string(kGizmo) + "/feedback", 10);
  }
  static void TearDownTestSuite() {
    panel_.reset();
    robot_.reset();
    rviz_.reset();
    executor_.reset();
    xvfb_.reset();
    registry_.reset();
    tf_.reset();
    fs::remove_all(behaviors_);
  }

  // What the MarkerArray display holds after each message.
  static void onMarkers(const visualization_msgs::MarkerArray::ConstPtr& array) {
    for (const auto& marker : array->markers) {
      if (marker.action == Marker::DELETE)
        shown_.erase({marker.ns, marker.id});
      else
        shown_[{marker.ns, marker.id}] = marker;
    }
  }
  static void onGizmo(const visualization_msgs::InteractiveMarkerInit::ConstPtr& init) { gizmo_state_ = *init; }

  static BehaviorTree& tree() { return robot_->replica().tree(); }
  static const NodeState* node(const std::string& name) { return tree().findByName(name); }
  static json fields(const std::string& name) { return json::parse(fieldsToJson(node(name)->definition())); }
  static std::vector<Marker> markersOf(const std::string& ns) {
    std::vector<Marker> out;
    for (const auto& [key, marker] : shown_)
      if (key.first == ns) out.push_back(marker);
    return out;
  }
  static std::vector<Marker> markersOf(const std::string& ns, int type) {
    std::vector<Marker> out;
    for (const auto& marker : markersOf(ns))
      if (marker.type == type) out.push_back(marker);
    return out;
  }
  static std::string ns(const std::string& name) { return "node/" + std::to_string(node(name)->id()); }
  // rviz draws a few frames a second under software GL on a busy machine: the screenshot (an
  // artifact to look at, no assertion reads it) waits until the panel shows `shown` and then a moment more.
  static void screenshot(const std::string& name, const std::function<bool(const json&)>& shown = {}) {
    if (shown) panel_->waitFor(shown, 5.0);
    spinUntil([] { return false; }, 2.0);
    std::string path = (fs::path(artifacts_) / name).string();
    ChildProcess shot({"import", "-display", display_, "-window", "root", path});
    EXPECT_EQ(shot.wait(20.0), 0) << "screenshot " << path;
  }
  static bool ready() {
    return up_ && spinUntil([] { return panel_->connected() && panel_->state().value("synchronized", false); }, 10.0);
  }
  // The hand's triad: its x arrow starts at the goal.
  static bool handTriadAt(const std::string& name, double x, double y, double z) {
    auto arrows = markersOf(ns(name), Marker::ARROW);
    if (arrows.empty() || arrows[0].points.size() != 2) return false;
    const auto& p = arrows[0].points[0];
    return arrows[0].header.frame_id == "door" && std::abs(p.x - x) < 1e-6 && std::abs(p.y - y) < 1e-6 &&
           std::abs(p.z - z) < 1e-6;
  }

  static inline bool up_ = false;
  static inline std::string artifacts_, display_;
  static inline fs::path behaviors_;
  static inline std::unique_ptr<ChildProcess> xvfb_, executor_, rviz_;
  static inline std::unique_ptr<ros::NodeHandle> handle_;
  static inline std::unique_ptr<tf2_ros::StaticTransformBroadcaster> tf_;
  static inline std::unique_ptr<PluginNodeTypeRegistry> registry_;
  static inline std::unique_ptr<OperatorReplica> robot_;
  static inline std::unique_ptr<PanelDriver> panel_;
  static inline ros::Subscriber markers_, gizmo_;
  static inline ros::Publisher feedback_;
  static inline std::map<std::pair<std::string, int>, Marker> shown_;
  static inline visualization_msgs::InteractiveMarkerInit gizmo_state_;
};

}  // namespace scene_testing
