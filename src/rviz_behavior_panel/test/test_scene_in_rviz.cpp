// The 3D authoring scene in a real rviz under Xvfb, against a real executor whose tree holds a
// walk, a hand pose goal and a screw motion (test-only node types with the scene's field names):
// the panel's MarkerArray shows them in their frames, the selected node gets the gizmo, gizmo
// feedback changes the robot's fields, and mirroring a subtree goes through ~mirror_node.
#include "scene_rviz_fixture.h"

using namespace scene_testing;

namespace {

TEST_F(SceneInRviz, MarkersShowTheGoalsInTheFramesTheirFieldsName) {
  ASSERT_FALSE(display_.empty()) << "no Xvfb display could be started";
  ASSERT_TRUE(robot_->waitForSync(20.0)) << "the executor did not load Scene.json (are the test node types found?)";
  ASSERT_TRUE(spinUntil([] { return panel_->connected() && panel_->state().value("synchronized", false); }, 60.0))
      << "rviz with the panel did not come up";
  up_ = true;
  ASSERT_TRUE(spinUntil(
      [] { return markersOf(ns("Approach"), Marker::CUBE).size() == 4 && !markersOf("execute_after").empty(); }, 10.0))
      << shown_.size() << " markers";

  auto soles = markersOf(ns("Approach"), Marker::CUBE);
  for (const auto& sole : soles) EXPECT_EQ(sole.header.frame_id, "door");
  EXPECT_NEAR(soles[0].pose.position.x, -1.2, 1e-6);
  EXPECT_NEAR(soles[3].pose.position.y, -0.15, 1e-6);
  EXPECT_NE(soles[0].color, soles[1].color) << "left and right are told apart";
  int numbers = 0;
  for (const auto& text : markersOf(ns("Approach"), Marker::TEXT_VIEW_FACING)) numbers += text.text.size() == 1;
  EXPECT_EQ(numbers, 4);

  EXPECT_TRUE(handTriadAt("Reach right handle", -0.25, -0.35, 1.0));
  EXPECT_EQ(markersOf(ns("Reach right handle"), Marker::ARROW).size(), 3u);

  auto axis = markersOf(ns("Turn right handle"), Marker::ARROW);
  auto helix = markersOf(ns("Turn right handle"), Marker::LINE_STRIP);
  ASSERT_EQ(axis.size(), 1u);
  ASSERT_EQ(helix.size(), 1u);
  EXPECT_EQ(axis[0].header.frame_id, "handle");
  EXPECT_EQ(helix[0].header.frame_id, "handle");
  EXPECT_NEAR(helix[0].points.back().x, 0.05, 1e-6);  // swept along the axis by the translation

  std::set<std::string> frames;
  for (const auto& text : markersOf("frames", Marker::TEXT_VIEW_FACING)) frames.insert(text.text);
  EXPECT_EQ(frames, (std::set<std::string>{"door", "handle"}));

  // The shape volume: a capsule along the door's x (pitch 90), in the door frame.
  auto capsule = markersOf(ns("Door ajar?"), Marker::CYLINDER);
  ASSERT_EQ(capsule.size(), 1u);
  EXPECT_EQ(capsule[0].header.frame_id, "door");
  EXPECT_NEAR(capsule[0].scale.z, 0.4, 1e-6);
  EXPECT_EQ(markersOf(ns("Door ajar?"), Marker::SPHERE).size(), 2u);

  // Walk -> hand (previous) in door; hand -> screw (named) drawn in handle and screw -> shape
  // (previous) drawn in door, both through tf.
  EXPECT_TRUE(spinUntil([] { return markersOf("execute_after", Marker::ARROW).size() == 3; }, 5.0))
      << markersOf("execute_after", Marker::ARROW).size();
  bool through_tf = false;
  for (const auto& link : markersOf("execute_after", Marker::ARROW))
    through_tf =
        through_tf || (link.header.frame_id == "handle" && link.points.size() == 2 && link.points[0].x < -0.15);
  EXPECT_TRUE(through_tf) << "the hand -> screw arrow starts at the hand goal, 25 cm before the handle";
  screenshot("scene_markers.png");
}

TEST_F(SceneInRviz, SelectingAPoseGoalHighlightsItAndShowsTheGizmo) {
  ASSERT_TRUE(ready()) << "rviz, the panel or the executor are not up (see the first test)";
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Reach right handle"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return markersOf(ns("Reach right handle"), Marker::CUBE).size() >= 4; }, 5.0))
      << "the selected goal is drawn as a hand";
  ASSERT_TRUE(spinUntil([] { return gizmo_state_.markers.size() == 1; }, 5.0));
  const auto& gizmo = gizmo_state_.markers[0];
  EXPECT_EQ(gizmo.header.frame_id, "door");
  EXPECT_NEAR(gizmo.pose.position.x, -0.25, 1e-6);
  EXPECT_NEAR(gizmo.pose.position.z, 1.0, 1e-6);
  EXPECT_EQ(gizmo.controls.size(), 6u);

  // A walk in footsteps mode has no pose gizmo, but one planar gizmo per footstep, on the sole.
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Approach"}})["error"], "");
  EXPECT_TRUE(spinUntil(
      [] {
        if (gizmo_state_.markers.size() != 4) return false;
        for (const auto& marker : gizmo_state_.markers)
          if (marker.name.rfind("footstep_", 0) != 0 || marker.header.frame_id != "door" || marker.controls.size() != 3)
            return false;
        return true;
      },
      5.0))
      << gizmo_state_.markers.size() << " gizmos";
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Reach right handle"}})["error"], "");
  EXPECT_TRUE(spinUntil([] { return gizmo_state_.markers.size() == 1; }, 5.0));
  screenshot("scene_selected_gizmo.png",
             [](const json& s) { return s.value("selected", 0u) == node("Reach right handle")->id(); });
}

TEST_F(SceneInRviz, DraggingTheGizmoWritesThePoseFieldsOnTheRobot) {
  ASSERT_TRUE(ready()) << "rviz, the panel or the executor are not up (see the first test)";
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Reach right handle"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return gizmo_state_.markers.size() == 1 && feedback_.getNumSubscribers() > 0; }, 5.0));
  // What rviz sends while the operator drags: pose updates, then mouse-up; 10 cm along x, turned 30 deg.
  visualization_msgs::InteractiveMarkerFeedback feedback;
  feedback.client_id = "/scene_test/drag";
  feedback.marker_name = gizmo_state_.markers[0].name;
  feedback.control_name = "move_x";
  feedback.header.frame_id = "door";
  feedback.pose = gizmo_state_.markers[0].pose;
  feedback.event_type = visualization_msgs::InteractiveMarkerFeedback::MOUSE_DOWN;
  feedback_.publish(feedback);
  feedback.event_type = visualization_msgs::InteractiveMarkerFeedback::POSE_UPDATE;
  feedback.pose.position.x = -0.2;
  feedback_.publish(feedback);
  feedback.pose.position.x = -0.15;
  tf2::Quaternion turned;
  turned.setRPY(0, 0, 30 * M_PI / 180);
  feedback.pose.orientation.x = turned.x();
  feedback.pose.orientation.y = turned.y();
  feedback.pose.orientation.z = turned.z();
  feedback.pose.orientation.w = turned.w();
  feedback.event_type = visualization_msgs::InteractiveMarkerFeedback::MOUSE_UP;
  feedback_.publish(feedback);

  ASSERT_TRUE(spinUntil(
      [] {
        json f = fields("Reach right handle");
        return f["x"] == -0.15 && f["yawDeg"] == 30.0;
      },
      5.0))
      << fields("Reach right handle").dump();
  json f = fields("Reach right handle");
  EXPECT_EQ(f["y"], -0.35);
  EXPECT_EQ(f["z"], 1.0);
  EXPECT_EQ(f["rollDeg"], 0.0);
  EXPECT_EQ(f["parentFrame"], "door");
  json state = panel_->waitFor(
      [](const json& s) { return s["message"].get<std::string>().find("applied by the robot") != std::string::npos; },
      5.0);
  EXPECT_NE(state["message"].get<std::string>().find("applied by the robot: yawDeg = 30"), std::string::npos)
      << state["message"];
  EXPECT_TRUE(spinUntil([] { return handTriadAt("Reach right handle", -0.15, -0.35, 1.0); }, 5.0))
      << "the markers follow the edit";
  screenshot("scene_after_gizmo_drag.png",
             [](const json& s) { return s["message"].get<std::string>().find("applied") != std::string::npos; });
}

TEST_F(SceneInRviz, DraggingAFootstepMovesThatStepOnTheRobot) {
  ASSERT_TRUE(ready()) << "rviz, the panel or the executor are not up (see the first test)";
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Approach"}})["error"], "");
  visualization_msgs::InteractiveMarker second;
  ASSERT_TRUE(spinUntil(
      [&] {
        for (const auto& marker : gizmo_state_.markers)
          if (marker.name == "footstep_2") second = marker;
        return !second.name.empty() && feedback_.getNumSubscribers() > 0;
      },
      5.0));
  EXPECT_NEAR(second.pose.position.x, -0.9, 1e-6);
  visualization_msgs::InteractiveMarkerFeedback feedback;
  feedback.client_id = "/scene_test/drag";
  feedback.marker_name = "footstep_2";
  feedback.control_name = "move_x";
  feedback.header.frame_id = "door";
  feedback.pose = second.pose;
  feedback.pose.position.x = -0.85;
  feedback.event_type = visualization_msgs::InteractiveMarkerFeedback::MOUSE_DOWN;
  feedback_.publish(feedback);
  feedback.event_type = visualization_msgs::InteractiveMarkerFeedback::MOUSE_UP;
  feedback_.publish(feedback);
  ASSERT_TRUE(spinUntil([] { return fields("Approach")["footsteps"][1]["x"] == -0.85; }, 5.0))
      << fields("Approach").dump();
  json steps = fields("Approach")["footsteps"];
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps[1]["side"], "right");
  EXPECT_EQ(steps[1]["y"], -0.1);
  EXPECT_EQ(steps[0]["x"], -1.2) << "the other steps stay";
  EXPECT_TRUE(spinUntil(
      [] {
        auto soles = markersOf(ns("Approach"), Marker::CUBE);
        return soles.size() == 4 && std::abs(soles[1].pose.position.x + 0.85) < 1e-6;
      },
      5.0))
      << "the sole follows";
  screenshot("scene_footstep_gizmos.png",
             [](const json& s) { return s.value("selected", 0u) == node("Approach")->id(); });
}

TEST_F(SceneInRviz, MirroringASubtreeGoesThroughTheExecutorAndShowsRefusals) {
  ASSERT_TRUE(ready()) << "rviz, the panel or the executor are not up (see the first test)";
  // The screw waits for "Reach right handle": mirroring the hand alone would rename it away.
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Reach right handle"}})["error"], "");
  json state = panel_->send({{"op", "click"}, {"button", "mirror"}}, 10.0);
  ASSERT_TRUE(state.value("refused", false)) << state["message"];
  EXPECT_NE(state["message"].get<std::string>().find("dangling reference"), std::string::npos) << state["message"];
  EXPECT_NE(node("Reach right handle"), nullptr);

  // The whole grasp mirrors: sides, names and the reference between them swap; y flips.
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Grasp right"}})["error"], "");
  state = panel_->send({{"op", "click"}, {"button", "mirror"}}, 10.0);
  ASSERT_FALSE(state.value("refused", true)) << state["message"];
  ASSERT_TRUE(
      spinUntil([] { return node("Reach left handle") != nullptr && node("Turn left handle") != nullptr; }, 5.0));
  json hand = fields("Reach left handle");
  EXPECT_EQ(hand["side"], "left");
  EXPECT_EQ(hand["y"], 0.35);
  EXPECT_EQ(node("Turn left handle")->definition().executeAfter, "Reach left handle");
  EXPECT_TRUE(spinUntil([] { return handTriadAt("Reach left handle", -0.15, 0.35, 1.0); }, 5.0));
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Reach left handle"}})["error"], "");
  screenshot("scene_after_mirror.png",
             [](const json& s) { return s.value("selected", 0u) == node("Reach left handle")->id(); });
}

// Where the robot is going: the executing action's goal is drawn as a goal (translucent hand, the
// executing color) even when the operator has another node selected.
TEST_F(SceneInRviz, TheExecutingActionIsDrawnAsItsGoal) {
  ASSERT_TRUE(ready()) << "rviz, the panel or the executor are not up (see the first test)";
  const std::string hand = node("Reach left handle") ? "Reach left handle" : "Reach right handle";
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Approach"}})["error"], "");
  ASSERT_TRUE(spinUntil([&] { return markersOf(ns(hand), Marker::CUBE).empty(); }, 5.0))
      << "an idle, unselected goal is a triad";
  ASSERT_EQ(panel_->send({{"op", "double_click"}, {"node", hand}})["error"], "");
  ASSERT_TRUE(spinUntil([&] { return tree().controls().nextExecutionIndex == node(hand)->leaf.index; }, 5.0));
  ASSERT_EQ(panel_->send({{"op", "click"}, {"button", "step"}})["error"], "");
  ASSERT_TRUE(spinUntil([&] { return node(hand)->leaf.isExecuting; }, 5.0));
  ASSERT_TRUE(spinUntil(
      [&] {
        auto parts = markersOf(ns(hand), Marker::CUBE);
        return parts.size() >= 4 && parts[0].color.g > 0.8 && parts[0].color.r < 0.5 && parts[0].color.a < 0.6;
      },
      3.0))
      << "the executing hand goal is a translucent green hand";
  screenshot("scene_executing_goal.png");
  ASSERT_TRUE(spinUntil([&] { return !node(hand)->leaf.isExecuting; }, 10.0));
  EXPECT_TRUE(spinUntil([&] { return markersOf(ns(hand), Marker::CUBE).empty(); }, 5.0)) << "done: back to a triad";
}

// A second operator in a second rviz process, editing the same node at the same time as the
// first: both replicas end with the robot's tree.
TEST_F(SceneInRviz, TwoRvizProcessesEditingConcurrentlyConverge) {
  ASSERT_TRUE(ready()) << "rviz, the panel or the executor are not up (see the first test)";
  std::ofstream(behaviors_ / "second.rviz")
      << "Panels:\n  - Class: rviz_behavior_panel/BehaviorTree\n    Name: Second operator\n    Executor: " << kExecutor
      << "\n    Marker Topic: /scene_test/second/markers\n    Gizmo Topic: /scene_test/second/gizmo\n"
         "Visualization Manager:\n  Class: \"\"\n  Displays:\n    - Class: rviz/Grid\n      Name: Grid\n      Enabled: "
         "true\n"
         "  Global Options:\n    Fixed Frame: world\nWindow Geometry:\n  Height: 700\n  Width: 900\n  X: 650\n  Y: "
         "250\n";
  ChildProcess second_rviz({"rviz", "-d", (behaviors_ / "second.rviz").string(), "__name:=scene_test_rviz_2"},
                           {"DISPLAY=" + display_, "LIBGL_ALWAYS_SOFTWARE=1", "BEHAVIOR_PANEL_TEST_HOOKS=1"});
  PanelDriver second("second_operator");
  ASSERT_TRUE(spinUntil([&] { return second.connected() && second.state().value("synchronized", false); }, 60.0))
      << "the second rviz did not come up";
  ASSERT_EQ(panel_->send({{"op", "select"}, {"node", "Settle"}})["error"], "");
  ASSERT_EQ(second.send({{"op", "select"}, {"node", "Settle"}})["error"], "");
  // Different fields of one node, and then one field from both, without waiting for each other.
  panel_->send({{"op", "edit"}, {"field", "duration"}, {"value", "0.7"}});
  second.send({{"op", "edit"}, {"field", "notes"}, {"value", "\"from the second rviz\""}});
  panel_->send({{"op", "edit"}, {"field", "notes"}, {"value", "\"from the first rviz\""}});
  second.send({{"op", "edit"}, {"field", "duration"}, {"value", "0.9"}});
  ASSERT_TRUE(spinUntil(
      [] {
        const auto& settle = node("Settle")->definition();
        const double duration = fields("Settle").value("duration", 0.0);
        return (settle.notes == "from the first rviz" || settle.notes == "from the second rviz") &&
               (duration == 0.7 || duration == 0.9);
      },
      5.0))
      << fields("Settle").dump();
  std::string robot;
  const bool converged = spinUntil(
      [&] {
        robot = rviz_behavior_panel::subtreeJson(*tree().rootDefinition());
        return panel_->state()["tree_json"] == robot && second.state()["tree_json"] == robot;
      },
      10.0);
  EXPECT_TRUE(converged) << "robot: " << robot << "\nfirst: " << panel_->state()["tree_json"]
                         << "\nsecond: " << second.state()["tree_json"];
  screenshot("two_rviz_processes.png", [](const json& s) { return s.value("selected", 0u) == node("Settle")->id(); });
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // The test-only node types: a package folder the executor, rviz and this process all find.
  const char* path = std::getenv("ROS_PACKAGE_PATH");
  std::string fixture = std::string(FIXTURE_PACKAGES) + (path ? std::string(":") + path : std::string());
  setenv("ROS_PACKAGE_PATH", fixture.c_str(), 1);
  ros::init(argc, argv, "test_scene_in_rviz");
  return RUN_ALL_TESTS();
}
