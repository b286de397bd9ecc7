// hsv_ball_detector: the OpenCV color-ball detector (hsv_ball_detector.h) as a ROS node beside the
// simulator's semantic stand-in; topics and parameters in hsv_ball_detector_ros.h. A bad
// configuration stops the node with the reason.
#include "hsv_ball_detector_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "hsv_ball_detector");
  ros::NodeHandle nh;
  ros::NodeHandle params("~");
  std::string error;
  const auto node = scene_objects_plugins::HsvBallDetectorNode::create(nh, params, &error);
  if (!node) {
    ROS_FATAL("hsv_ball_detector: %s", error.c_str());
    return 1;
  }
  ros::spin();
  return 0;
}
