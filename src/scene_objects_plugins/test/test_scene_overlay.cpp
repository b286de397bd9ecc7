// The first-person overlay (scene_overlay.h): masks tinted by class, tracks and frames projected
// where the pinhole model puts them, nothing drawn for what is behind the camera.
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
