// The first-person overlay (scene_overlay.h): masks tinted by class, tracks and frames projected
// where the pinhole model puts them, nothing drawn for what is behind the camera.
#include <cstdlib>

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "scene_objects_plugins/scene_overlay.h"

using namespace scene_objects_plugins;

namespace {
const PinholeIntrinsics kCamera{200.0, 200.0, 160.0, 90.0};  // 320x180

cv::Mat gray() { return cv::Mat(180, 320, CV_8UC3, cv::Scalar::all(100)); }

int changedPixels(const cv::Mat& a, const cv::Mat& b, const cv::Rect& region) {
  cv::Mat diff;
  cv::absdiff(a(region), b(region), diff);
  cv::Mat any;
  cv::transform(diff, any, cv::Matx13f(1, 1, 1));
  return cv::countNonZero(any);
}
}  // namespace

TEST(SceneOverlay, ClassColorsAreStableAndDiffer) {
  EXPECT_EQ(classColor("door_lever"), classColor("door_lever"));
  EXPECT_NE(classColor("door_lever"), classColor("door_panel"));
  EXPECT_NE(classColor("sports_ball/yellow"), classColor("sports_ball/blue"));
}

TEST(SceneOverlay, ProjectsLikeAPinholeAndRefusesPointsBehind) {
  cv::Point2d pixel;
  ASSERT_TRUE(projectToPixel(kCamera, {0.1, -0.05, 1.0}, pixel));
  EXPECT_DOUBLE_EQ(pixel.x, 180.0);
  EXPECT_DOUBLE_EQ(pixel.y, 80.0);
  EXPECT_FALSE(projectToPixel(kCamera, {0.0, 0.0, -1.0}, pixel));
  EXPECT_FALSE(projectToPixel(PinholeIntrinsics{}, {0.0, 0.0, 1.0}, pixel));  // no camera_info yet
}

TEST(SceneOverlay, TintsOnlyTheMaskPixelsTowardTheClassColor) {
  OverlayContent content;
  content.camera = kCamera;
  OverlayDetection ball;
  ball.class_name = "sports_ball/yellow";
  ball.confidence = 0.9;
  ball.box = cv::Rect(100, 100, 20, 20);
  ball.mask = cv::Mat::zeros(20, 20, CV_8UC1);
  ball.mask(cv::Rect(5, 5, 10, 10)).setTo(255);
  content.detections.push_back(ball);
  const cv::Mat before = gray();
  cv::Mat image = before.clone();
  drawSceneOverlay(content, image);
  // Inside the mask (away from the box outline): every pixel moved toward the class color.
  const cv::Rect inside(106, 106, 8, 8);
  EXPECT_EQ(changedPixels(before, image, inside), inside.area());
  const cv::Scalar color = classColor(ball.class_name);
  const cv::Vec3b tinted = image.at<cv::Vec3b>(110, 110);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(tinted[c], 0.55 * 100 + 0.45 * color[c], 1.0) << "channel " << c;
  // Inside the box but outside the mask and the outline: untouched.
  EXPECT_EQ(changedPixels(before, image, cv::Rect(102, 102, 3, 3)), 0);
  // Far from everything drawn: untouched.
  EXPECT_EQ(changedPixels(before, image, cv::Rect(200, 20, 100, 60)), 0);
}

TEST(SceneOverlay, DrawsTracksAndFramesWhereTheyProjectAndSkipsThoseBehind) {
  OverlayContent content;
  content.camera = kCamera;
  OverlayTrack track;
  track.label = "#1";
  track.position_in_camera = {-0.4, 0.0, 1.0};  // pixel (80, 90)
  track.stable = true;
  content.tracks.push_back(track);
  OverlayFrame frame;
  frame.name = "door";
  frame.pose_in_camera.translation() = Eigen::Vector3d(0.4, 0.2, 2.0);  // pixel (200, 110)
  content.frames.push_back(frame);
  OverlayFrame behind;
  behind.name = "behind";
  behind.pose_in_camera.translation() = Eigen::Vector3d(0.0, 0.0, -1.0);
  content.frames.push_back(behind);
  const cv::Mat before = gray();
  cv::Mat image = before.clone();
  drawSceneOverlay(content, image);
  EXPECT_EQ(image.at<cv::Vec3b>(90, 80), cv::Vec3b(0, 220, 0));  // stable: a filled green dot
  // The frame's x axis (red, BGR) runs 0.1 m along the optical x from (200, 110): 10 px right.
  EXPECT_EQ(image.at<cv::Vec3b>(110, 205), cv::Vec3b(0, 0, 255));
  EXPECT_GT(changedPixels(before, image, cv::Rect(195, 105, 15, 10)), 10);
  // Nothing in the top-left corner, where a point behind the camera must not land.
  EXPECT_EQ(changedPixels(before, image, cv::Rect(0, 0, 60, 40)), 0);
}

TEST(SceneOverlay, ABadImageOrMaskDrawsNothingAndDoesNotCrash) {
  OverlayContent content;
  content.camera = kCamera;
  OverlayDetection odd;
  odd.class_name = "cup";
  odd.box = cv::Rect(300, 170, 50, 50);     // partly outside the image
  odd.mask = cv::Mat::ones(3, 3, CV_8UC1);  // not the box's size: the box alone is drawn
  content.detections.push_back(odd);
  cv::Mat image = gray();
  EXPECT_NO_THROW(drawSceneOverlay(content, image));
  cv::Mat mono(10, 10, CV_8UC1, cv::Scalar(7));
  EXPECT_NO_THROW(drawSceneOverlay(content, mono));
  EXPECT_EQ(cv::countNonZero(mono != 7), 0);
}

// The selected action's goal: a hand-sized box, a shape sphere, an arrow and a label, each where
// the pinhole model puts it, outlines only (the pixels inside stay the image's); parts behind the
// camera draw nothing.
TEST(SceneOverlay, DrawsTheSelectedGoalWhereItProjects) {
  OverlayContent content;
  content.camera = kCamera;
  OverlayGoalPart box;
  box.kind = OverlayGoalPart::Kind::Box;
  box.pose_in_camera.translation() = Eigen::Vector3d(-0.2, 0.0, 1.0);  // projects to (120, 90)
  box.scale = Eigen::Vector3d(0.1, 0.1, 0.1);  // 20 px across at 1 m, less the far face's shrink
  box.color = cv::Scalar(0, 255, 255);
  content.goal.push_back(box);
  OverlayGoalPart sphere;
  sphere.kind = OverlayGoalPart::Kind::Sphere;
  sphere.pose_in_camera.translation() = Eigen::Vector3d(0.2, 0.0, 1.0);  // (200, 90), 20 px radius
  sphere.scale = Eigen::Vector3d::Constant(0.2);
  sphere.color = cv::Scalar(255, 0, 255);
  content.goal.push_back(sphere);
  OverlayGoalPart arrow;
  arrow.kind = OverlayGoalPart::Kind::Arrow;
  arrow.points = {Eigen::Vector3d(0.0, 0.3, 1.0), Eigen::Vector3d(0.1, 0.3, 1.0)};  // (160, 150) to (180, 150)
  arrow.color = cv::Scalar(0, 0, 255);
  content.goal.push_back(arrow);
  OverlayGoalPart label;
  label.kind = OverlayGoalPart::Kind::Text;
  label.pose_in_camera.translation() = Eigen::Vector3d(0.0, -0.3, 1.0);  // (160, 30)
  label.text = "GraspRight";
  label.color = cv::Scalar(255, 255, 255);
  content.goal.push_back(label);
  OverlayGoalPart behind = sphere;
  behind.pose_in_camera.translation() = Eigen::Vector3d(0.0, 0.0, -1.0);
  content.goal.push_back(behind);

  const cv::Mat before = gray();
  cv::Mat image = before.clone();
  drawSceneOverlay(content, image);
  auto isColor = [&](int x, int y, const cv::Scalar& color) {
    const cv::Vec3b pixel = image.at<cv::Vec3b>(y, x);
    return std::abs(pixel[0] - color[0]) + std::abs(pixel[1] - color[1]) + std::abs(pixel[2] - color[2]) < 120;
  };
  // The box's near face spans 120 +- 10.5 px, its far face 120 +- 9.5: its outline crosses the row
  // through its center near x = 110 and 130, and its center stays the image's.
  int box_edge = 0;
  for (int x = 105; x <= 135; ++x) box_edge += isColor(x, 90, box.color);
  EXPECT_GE(box_edge, 2);
  EXPECT_EQ(changedPixels(before, image, cv::Rect(117, 87, 6, 6)), 0);
  // The sphere's circle: 20 px from its center, left, right, above and below; nothing at its center.
  for (const cv::Point& at : {cv::Point(180, 90), cv::Point(220, 90), cv::Point(200, 70), cv::Point(200, 110)}) {
    int hits = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) hits += isColor(at.x + dx, at.y + dy, sphere.color);
    EXPECT_GT(hits, 0) << "circle near " << at;
  }
  EXPECT_EQ(changedPixels(before, image, cv::Rect(195, 85, 10, 10)), 0);
  // The arrow along its row, and the label's strip where its point projects.
  for (int x = 162; x <= 175; x += 4) EXPECT_TRUE(isColor(x, 150, arrow.color)) << "arrow at x " << x;
  EXPECT_GT(changedPixels(before, image, cv::Rect(160, 18, 60, 12)), 100);
  // Away from every part: untouched (the part behind the camera drew nothing).
  EXPECT_EQ(changedPixels(before, image, cv::Rect(0, 120, 100, 60)), 0);
  EXPECT_EQ(changedPixels(before, image, cv::Rect(250, 120, 70, 60)), 0);
}
