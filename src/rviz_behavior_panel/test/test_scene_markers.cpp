// The 3D scene from field declarations: geometry read by field names, markers in the fields' frames,
// only changes published, and the gizmo's field writes. No master, no rviz.
#include <cmath>

#include <gtest/gtest.h>

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

#include "rviz_behavior_panel/gizmo_pose.h"
#include "rviz_behavior_panel/scene_markers.h"
#include "scene_test_node_types.h"

using namespace rviz_behavior_panel;
using behavior_core::BehaviorTree;
using behavior_core::NodeDefinition;
using visualization_msgs::Marker;

namespace {

class SceneTree : public ::testing::Test {
 protected:
  void SetUp() override {
    auto root = std::make_shared<behavior_core::ControlDefinition>();
    root->name = "Root";
    hand_ = std::make_shared<panel_test_nodes::HandPoseDefinition>();
    hand_->name = "Reach";
    hand_->parentFrame = "door";
    hand_->x = 0.4;
    hand_->y = -0.1;
    hand_->z = 1.0;
    hand_->yawDeg = 90;
    walk_ = std::make_shared<panel_test_nodes::WalkDefinition>();
    walk_->name = "Walk";
    walk_->footsteps = {{"left", 0.3, 0.1, 0, 0}, {"right", 0.6, -0.1, 0, 45}, {"left", 0.9, 0.1, 0.05, 0}};
    screw_ = std::make_shared<panel_test_nodes::ScrewDefinition>();
    screw_->name = "Turn";
    screw_->objectFrame = "handle";
    screw_->screwAxisPose = {0.1, 0, 0, 0, 0, 90};  // axis along the handle frame's y
    screw_->translation = 0.2;
    screw_->rotationDeg = 180;
    screw_->executeAfter = "Reach";
    auto plain = std::make_shared<panel_test_nodes::TimedDefinition>();
    plain->name = "Plain";
    root->children() = {walk_, hand_, plain, screw_};
    tree_ = std::make_unique<BehaviorTree>(root);
  }
  const behavior_core::NodeState& node(const std::string& name) { return *tree_->findByName(name); }
  std::vector<NodeGeometry> scene(behavior_core::NodeId selected = 0) {
    return readSceneGeometry(*tree_, selected, "world");
  }

  std::shared_ptr<panel_test_nodes::HandPoseDefinition> hand_;
  std::shared_ptr<panel_test_nodes::WalkDefinition> walk_;
  std::shared_ptr<panel_test_nodes::ScrewDefinition> screw_;
  std::unique_ptr<BehaviorTree> tree_;
};

int count(const std::vector<Marker>& markers, int type) {
  int n = 0;
  for (const auto& m : markers) n += m.type == type;
  return n;
}

TEST_F(SceneTree, GeometryComesFromTheFieldNames) {
  auto hand = readGeometry(node("Reach"), "world");
  ASSERT_TRUE(hand && hand->pose);
  EXPECT_EQ(hand->pose->frame, "door");
  EXPECT_DOUBLE_EQ(hand->pose->x, 0.4);
  EXPECT_DOUBLE_EQ(hand->pose->yaw_deg, 90);
  EXPECT_EQ(hand->side, "left");
  EXPECT_EQ(hand->label, "1 Reach");
  auto walk = readGeometry(node("Walk"), "world");
  ASSERT_TRUE(walk);
  ASSERT_EQ(walk->footsteps.size(), 3u);
  EXPECT_FALSE(walk->footsteps[1].left);
  EXPECT_DOUBLE_EQ(walk->footsteps[1].yaw_deg, 45);
  EXPECT_EQ(walk->footstep_frame, "world");
  auto screw = readGeometry(node("Turn"), "world");
  ASSERT_TRUE(screw && screw->screw);
  EXPECT_EQ(screw->screw->frame, "handle");
  EXPECT_DOUBLE_EQ(screw->screw->rotation_deg, 180);
  EXPECT_FALSE(readGeometry(node("Plain"), "world"));
  EXPECT_FALSE(readGeometry(node("Root"), "world"));

  auto all = scene(node("Reach").id());
  ASSERT_EQ(all.size(), 3u);
  EXPECT_TRUE(all[1].selected);
  EXPECT_EQ(all[1].execute_after, node("Walk").id());  // Previous: the walk before it
  EXPECT_FALSE(all[1].execute_after_named);
  EXPECT_EQ(all[2].execute_after, node("Reach").id());  // named
  EXPECT_TRUE(all[2].execute_after_named);
}

TEST_F(SceneTree, PoseGoalIsATriadInItsParentFrameAndAHandWhenSelected) {
  auto idle = nodeMarkers(*readGeometry(node("Reach"), "world"));
  ASSERT_EQ(count(idle, Marker::ARROW), 3);
  EXPECT_EQ(count(idle, Marker::CUBE), 0);
  for (const auto& marker : idle) {
    EXPECT_EQ(marker.header.frame_id, "door");
    EXPECT_EQ(marker.ns, nodeNamespace(node("Reach").id()));
  }
  // The x arrow starts at the goal and points along the goal's x: yaw 90 turns it onto the frame's y.
  const Marker& x_axis = idle[0];
  ASSERT_EQ(x_axis.points.size(), 2u);
  EXPECT_NEAR(x_axis.points[0].x, 0.4, 1e-9);
  EXPECT_NEAR(x_axis.points[0].z, 1.0, 1e-9);
  EXPECT_NEAR(x_axis.points[1].x, 0.4, 1e-9);
  EXPECT_GT(x_axis.points[1].y, x_axis.points[0].y + 0.05);

  auto geometry = *readGeometry(node("Reach"), "world");
  geometry.selected = true;
  auto selected = nodeMarkers(geometry);
  EXPECT_GE(count(selected, Marker::CUBE), 4);  // palm and fingers: the goal the robot is going to
  for (const auto& marker : selected) {
    if (marker.type == Marker::CUBE) {
      EXPECT_LT(marker.color.a, 0.6) << "goals are translucent";
    }
  }
  geometry.selected = false;
  geometry.status = GeometryStatus::Executing;
  EXPECT_GE(count(nodeMarkers(geometry), Marker::CUBE), 4);
}

TEST_F(SceneTree, StatusColorsTheLabelAndFailedGoalsStayDrawn) {
  auto label = [](const std::vector<Marker>& markers) {
    for (const auto& m : markers)
      if (m.type == Marker::TEXT_VIEW_FACING) return m.color;
    return std_msgs::ColorRGBA();
  };
  tree_->findByName("Reach")->leaf.isNextForExecution = true;
  auto next = label(nodeMarkers(*readGeometry(node("Reach"), "world")));
  tree_->findByName("Reach")->leaf.isExecuting = true;
  auto executing = label(nodeMarkers(*readGeometry(node("Reach"), "world")));
  tree_->findByName("Reach")->leaf.hasFailed = true;
  auto failed_markers = nodeMarkers(*readGeometry(node("Reach"), "world"));
  auto failed = label(failed_markers);
  EXPECT_GT(next.b, next.r);            // blue
  EXPECT_GT(executing.g, executing.r);  // green
  EXPECT_GT(failed.r, failed.g);        // red
  EXPECT_GE(count(failed_markers, Marker::CUBE), 4) << "a failed goal stays drawn as a goal, to inspect and fix";
}

TEST_F(SceneTree, FootstepsAreNumberedSoleBoxesColoredBySide) {
  auto markers = nodeMarkers(*readGeometry(node("Walk"), "world"));
  std::vector<Marker> soles, numbers;
  for (const auto& m : markers) (m.type == Marker::CUBE ? soles : numbers).push_back(m);
  ASSERT_EQ(soles.size(), 3u);
  EXPECT_NEAR(soles[1].pose.position.x, 0.6, 1e-9);
  EXPECT_NEAR(soles[1].pose.position.y, -0.1, 1e-9);
  EXPECT_NEAR(soles[0].scale.x, 0.22, 1e-9);
  double roll, pitch, yaw;
  tf2::Matrix3x3(tf2::Quaternion(soles[1].pose.orientation.x, soles[1].pose.orientation.y, soles[1].pose.orientation.z,
                                 soles[1].pose.orientation.w))
      .getRPY(roll, pitch, yaw);
  EXPECT_NEAR(yaw, M_PI / 4, 1e-9);
  EXPECT_EQ(soles[0].color, soles[2].color);
  EXPECT_NE(soles[0].color, soles[1].color);
  int texts = 0;
  for (const auto& m : numbers)
    if (m.type == Marker::TEXT_VIEW_FACING && m.text == std::to_string(texts + 1)) ++texts;
  EXPECT_EQ(texts, 3);
}

TEST_F(SceneTree, ScrewIsAnAxisArrowAndAHelixSweptFromItsStart) {
  auto markers = nodeMarkers(*readGeometry(node("Turn"), "world"));
  const Marker* axis = nullptr;
  const Marker* helix = nullptr;
  for (const auto& m : markers) {
    EXPECT_EQ(m.header.frame_id, "handle");
    if (m.type == Marker::ARROW) axis = &m;
    if (m.type == Marker::LINE_STRIP) helix = &m;
  }
  ASSERT_TRUE(axis && helix);
  EXPECT_NEAR(axis->points[0].x, 0.1, 1e-9);
  EXPECT_NEAR(axis->points[1].x, 0.1, 1e-9);  // yaw 90: the axis runs along the frame's y
  EXPECT_GT(axis->points[1].y, 0.25);
  ASSERT_GT(helix->points.size(), 10u);
  const auto& first = helix->points.front();
  const auto& last = helix->points.back();
  EXPECT_NEAR(first.y, 0.0, 1e-9);  // starts at the axis' start, a radius off it
  EXPECT_NEAR(last.y, 0.2, 1e-9);   // advanced by the translation
  EXPECT_NEAR(std::hypot(first.x - 0.1, first.z), std::hypot(last.x - 0.1, last.z), 1e-9);
  EXPECT_NEAR(first.x - 0.1, -(last.x - 0.1), 1e-9);  // half a turn
}

TEST_F(SceneTree, ExecuteAfterArrowsLinkGoalsAcrossFrames) {
  auto all = scene();
  // Without tf the hand (door) and the screw (handle) cannot be related; the walk and the hand neither.
  EXPECT_TRUE(dependencyArrows(all, {}).empty());
  FrameLookup lookup = [](const std::string& target, const std::string& source, tf2::Transform& out) {
    if (target == "handle" && source == "door") {
      out = tf2::Transform(tf2::Quaternion::getIdentity(), tf2::Vector3(-1, 0, 0));
      return true;
    }
    return false;
  };
  auto arrows = dependencyArrows(all, lookup);
  ASSERT_EQ(arrows.size(), 1u);
  EXPECT_EQ(arrows[0].header.frame_id, "handle");
  ASSERT_EQ(arrows[0].points.size(), 2u);
  // From the hand goal (0.4, -0.1, 1.0 in door = -0.6, -0.1, 1.0 in handle) toward the axis start.
  EXPECT_LT(arrows[0].points[0].x, -0.4);
  EXPECT_GT(arrows[0].points[1].x, -0.1);
}

TEST_F(SceneTree, OnlyChangesArePublishedAndGoneMarkersDeleted) {
  SceneMarkers markers;
  auto first = markers.update(scene(), {}, "world");
  EXPECT_FALSE(first.markers.empty());
  const std::size_t shown = markers.shown().size();
  EXPECT_EQ(first.markers.size(), shown);
  // Referenced frames get a triad and a name; the fixed frame does not.
  int frame_names = 0;
  for (const auto& [key, marker] : markers.shown())
    if (key.first == kFramesNamespace && marker.type == Marker::TEXT_VIEW_FACING) {
      ++frame_names;
      EXPECT_TRUE(marker.text == "door" || marker.text == "handle") << marker.text;
    }
  EXPECT_EQ(frame_names, 2);

  EXPECT_TRUE(markers.update(scene(), {}, "world").markers.empty());

  hand_->x = 0.5;  // one field of one node
  auto moved = markers.update(scene(), {}, "world");
  ASSERT_FALSE(moved.markers.empty());
  for (const auto& m : moved.markers) EXPECT_EQ(m.ns, nodeNamespace(node("Reach").id()));

  walk_->footsteps.pop_back();
  auto fewer = markers.update(scene(), {}, "world");
  int deleted = 0;
  for (const auto& m : fewer.markers) deleted += m.action == Marker::DELETE;
  EXPECT_EQ(deleted, 2);  // the last sole and its number
  EXPECT_EQ(markers.shown().size(), shown - 2);

  auto cleared = markers.clear();
  EXPECT_EQ(cleared.markers.size(), shown - 2);
  EXPECT_TRUE(markers.shown().empty());
}

TEST(ShapeVolumes, CapsulesAndSpheresSitAtThePoseInTheirFrame) {
  auto root = std::make_shared<behavior_core::ControlDefinition>();
  auto shape = std::make_shared<panel_test_nodes::ShapeDefinition>();
  shape->name = "Door open?";
  shape->parentFrame = "door";
  shape->x = 0.3;
  shape->z = 1.0;
  shape->pitchDeg = 90;  // the capsule's axis (its z) along the door's x
  root->children() = {shape};
  BehaviorTree tree(root);
  auto geometry = readGeometry(*tree.findByName("Door open?"), "world");
  ASSERT_TRUE(geometry && geometry->shape && geometry->pose);
  auto markers = nodeMarkers(*geometry);
  EXPECT_EQ(count(markers, Marker::CYLINDER), 1);
  EXPECT_EQ(count(markers, Marker::SPHERE), 2);
  EXPECT_EQ(count(markers, Marker::CUBE), 0) << "a volume is not a hand";
  for (const auto& m : markers) {
    EXPECT_EQ(m.header.frame_id, "door");
    if (m.type == Marker::CYLINDER) {
      EXPECT_NEAR(m.scale.x, 0.2, 1e-9);
      EXPECT_NEAR(m.scale.z, 0.3, 1e-9);
      EXPECT_NEAR(m.pose.position.x, 0.3, 1e-9);
    }
    if (m.type == Marker::SPHERE) {
      EXPECT_NEAR(std::abs(m.pose.position.x - 0.3), 0.15, 1e-9) << "caps on the axis";
    }
  }
  shape->shape = "sphere";
  markers = nodeMarkers(*readGeometry(*tree.findByName("Door open?"), "world"));
  EXPECT_EQ(count(markers, Marker::SPHERE), 1);
  EXPECT_EQ(count(markers, Marker::CYLINDER), 0);
}

TEST_F(SceneTree, AWalksGoalStanceIsTwoSolesAndItsGizmoOnlyMovesWhatItDeclares) {
  auto footsteps = readGeometry(node("Walk"), "world");
  ASSERT_TRUE(footsteps);
  EXPECT_FALSE(footsteps->pose) << "footsteps mode: x, y, yawDeg are unused";
  walk_->mode = "goal";
  walk_->footsteps.clear();
  walk_->x = 1.0;
  walk_->yawDeg = 90;
  auto goal = readGeometry(node("Walk"), "world");
  ASSERT_TRUE(goal && goal->pose && goal->stance);
  EXPECT_EQ(goal->pose_fields, (std::array<bool, 6>{true, true, false, false, false, true}));
  auto markers = nodeMarkers(*goal);
  ASSERT_EQ(count(markers, Marker::CUBE), 2);
  for (const auto& m : markers) {
    if (m.type == Marker::CUBE) {
      // Heading along y (yaw 90): the feet sit 10 cm either side of the stance, along x.
      EXPECT_NEAR(std::abs(m.pose.position.x - 1.0), 0.1, 1e-9);
      EXPECT_NEAR(m.pose.position.y, 0.0, 1e-9);
    }
  }
  // A hand pose declares all six.
  EXPECT_EQ(readGeometry(node("Reach"), "world")->pose_fields,
            (std::array<bool, 6>{true, true, true, true, true, true}));
}

TEST(GizmoPose, DraggingWritesOnlyTheFieldsThatChanged) {
  PoseGoal goal{"door", 0.4, -0.1, 1.0, 0, 0, 90};
  geometry_msgs::Pose pose = toPoseMessage(goal);
  EXPECT_TRUE(changedPoseFields(goal, pose).empty());

  pose.position.x = 0.5234;
  auto changed = changedPoseFields(goal, pose);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].first, "x");
  EXPECT_DOUBLE_EQ(changed[0].second, 0.523);  // rounded like files

  tf2::Quaternion turned;
  turned.setRPY(0, 0, -30 * M_PI / 180);
  pose = toPoseMessage(goal);
  pose.orientation.x = turned.x();
  pose.orientation.y = turned.y();
  pose.orientation.z = turned.z();
  pose.orientation.w = turned.w();
  changed = changedPoseFields(goal, pose);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].first, "yawDeg");
  EXPECT_NEAR(changed[0].second, -30, 1e-9);
  EXPECT_DOUBLE_EQ(withFields(goal, changed).yaw_deg, changed[0].second);

  // The same rotation written another way (roll 180, pitch 180, yaw -90) is no change.
  PoseGoal flipped{"door", 0.4, -0.1, 1.0, 180, 180, -90};
  EXPECT_TRUE(changedPoseFields(flipped, toPoseMessage(goal)).empty());
}

TEST(GizmoPose, DraggingAFootstepRewritesTheStepsWithThatOneMoved) {
  std::vector<FootstepGoal> steps{{true, 0.3, 0.1, 0.0, 0}, {false, 0.6, -0.1, 0.05, 0}};
  geometry_msgs::Pose pose = toPoseMessage(steps[1]);
  EXPECT_EQ(pose.position.z, 0.05);
  EXPECT_FALSE(movedFootstepsJson(steps, 1, pose)) << "not moved";
  pose.position.x = 0.7504;
  tf2::Quaternion turned;
  turned.setRPY(0, 0, 20 * M_PI / 180);
  pose.orientation.x = turned.x();
  pose.orientation.y = turned.y();
  pose.orientation.z = turned.z();
  pose.orientation.w = turned.w();
  auto moved = movedFootstepsJson(steps, 1, pose);
  ASSERT_TRUE(moved);
  EXPECT_EQ(
      *moved,
      R"([{"side":"left","x":0.3,"y":0.1,"z":0.0,"yawDeg":0.0},{"side":"right","x":0.75,"y":-0.1,"z":0.05,"yawDeg":20.0}])");
  EXPECT_FALSE(movedFootstepsJson(steps, 5, pose)) << "no such step";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// The selected node alone, for the first-person overlay: each message starts by clearing the last
// selection, then carries the node's markers in namespace "selected"; no selection clears only.
TEST_F(SceneTree, TheSelectedGoalAloneReplacesTheLastSelection) {
  auto geometry = *readGeometry(node("Reach"), "world");
  geometry.selected = true;
  const auto goal = selectedGoalMarkers(geometry);
  ASSERT_GE(goal.markers.size(), 2u);
  EXPECT_EQ(goal.markers[0].action, Marker::DELETEALL);
  const auto node_markers = nodeMarkers(geometry);
  ASSERT_EQ(goal.markers.size(), node_markers.size() + 1);
  for (std::size_t i = 1; i < goal.markers.size(); ++i) {
    EXPECT_EQ(goal.markers[i].ns, "selected");
    EXPECT_EQ(goal.markers[i].header.frame_id, "door");
    EXPECT_EQ(goal.markers[i].type, node_markers[i - 1].type);
  }
  EXPECT_GE(count(goal.markers, Marker::CUBE), 4);  // the hand, as rviz shows it
  const auto none = selectedGoalMarkers(std::nullopt);
  ASSERT_EQ(none.markers.size(), 1u);
  EXPECT_EQ(none.markers[0].action, Marker::DELETEALL);
}
