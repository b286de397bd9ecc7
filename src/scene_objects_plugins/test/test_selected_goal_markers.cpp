// The panel's selected-goal markers as the overlay keeps them: DELETEALL starts a new selection,
// DELETE and ADD edit it, each marker lands in the camera frame through its own frame's pose, and
// what cannot be drawn (a frame tf2 does not know, a mesh) is left out.
#include <gtest/gtest.h>

#include "scene_objects_plugins/selected_goal_markers.h"

using namespace scene_objects_plugins;
using visualization_msgs::Marker;

namespace {
Marker marker(const std::string& frame, int id, int type, int action = Marker::ADD) {
  Marker m;
  m.header.frame_id = frame;
  m.ns = "selected";
  m.id = id;
  m.type = type;
  m.action = action;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 0.1;
  m.color.r = 1.0f;
  m.color.a = 0.45f;
  return m;
}

// door_lever is 1 m ahead of the camera, turned 90 deg about the optical z; pelvis is unknown.
bool lookup(const std::string& frame, Eigen::Isometry3d& pose) {
  if (frame != "door_lever") return false;
  pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return true;
}
}  // namespace

TEST(SelectedGoalMarkers, EachSelectionReplacesTheLastAndPartsLandInTheCameraFrame) {
  SelectedGoalMarkers goal;
  visualization_msgs::MarkerArray first;
  first.markers = {marker("", 0, Marker::ARROW, Marker::DELETEALL), marker("door_lever", 0, Marker::CUBE),
                   marker("door_lever", 1, Marker::SPHERE), marker("pelvis", 2, Marker::CUBE)};
  first.markers[1].pose.position.x = 0.2;  // 0.2 m along the lever's x: the camera's y
  goal.apply(first);
  EXPECT_EQ(goal.size(), 3u);
  std::size_t skipped = 99;
  auto parts = goal.parts(lookup, &skipped);
  ASSERT_EQ(parts.size(), 2u);  // pelvis: no transform
  EXPECT_EQ(skipped, 0u);
  EXPECT_EQ(parts[0].kind, OverlayGoalPart::Kind::Box);
  EXPECT_TRUE(parts[0].pose_in_camera.translation().isApprox(Eigen::Vector3d(0.0, 0.2, 1.0), 1e-9));
  EXPECT_EQ(parts[0].color, cv::Scalar(0, 0, 255));  // red, opaque in the image
  EXPECT_EQ(parts[1].kind, OverlayGoalPart::Kind::Sphere);

  // The next selection: DELETEALL first, so nothing of the last one is left.
  visualization_msgs::MarkerArray second;
  second.markers = {marker("", 0, Marker::ARROW, Marker::DELETEALL), marker("door_lever", 0, Marker::TEXT_VIEW_FACING),
                    marker("door_lever", 1, Marker::MESH_RESOURCE)};
  second.markers[1].text = "TurnLever";
  goal.apply(second);
  parts = goal.parts(lookup, &skipped);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].kind, OverlayGoalPart::Kind::Text);
  EXPECT_EQ(parts[0].text, "TurnLever");
  EXPECT_EQ(skipped, 1u);  // the mesh

  visualization_msgs::MarkerArray removal;
  removal.markers = {marker("door_lever", 0, Marker::TEXT_VIEW_FACING, Marker::DELETE)};
  goal.apply(removal);
  EXPECT_EQ(goal.parts(lookup).size(), 0u);
  EXPECT_EQ(goal.size(), 1u);  // the mesh, kept but not drawn
}

TEST(SelectedGoalMarkers, AnArrowKeepsItsPointsAndAZeroQuaternionIsTheIdentity) {
  SelectedGoalMarkers goal;
  visualization_msgs::MarkerArray update;
  Marker arrow = marker("door_lever", 3, Marker::ARROW);
  arrow.pose.orientation.w = 0.0;  // all zero: rviz draws it unrotated
  geometry_msgs::Point from, to;
  to.x = 0.3;
  arrow.points = {from, to};
  update.markers = {arrow};
  goal.apply(update);
  const auto parts = goal.parts(lookup);
  ASSERT_EQ(parts.size(), 1u);
  ASSERT_EQ(parts[0].points.size(), 2u);
  // The lever's x is the camera's y: the arrow's tip 0.3 m down the image.
  EXPECT_TRUE((parts[0].pose_in_camera * parts[0].points[1]).isApprox(Eigen::Vector3d(0.0, 0.3, 1.0), 1e-9));
  EXPECT_TRUE(goal.parts(nullptr).empty());  // no tf2 at all: nothing placed
}
