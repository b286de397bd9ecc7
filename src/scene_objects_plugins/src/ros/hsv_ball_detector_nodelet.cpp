// scene_objects_plugins/HsvBallDetector: the color-ball detector as a nodelet. In the robot's
// manager beside the simulator's camera it takes each image by pointer; topics and parameters are
// the `hsv_ball_detector` executable's (hsv_ball_detector_ros.h).
#include "hsv_ball_detector_ros.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace scene_objects_plugins {
class HsvBallDetectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    std::string error;
    node_ = HsvBallDetectorNode::create(getNodeHandle(), getPrivateNodeHandle(), &error);
    // A bad configuration leaves this nodelet without subscriptions, saying why; the manager and
    // whatever else it holds (the robot) keep running.
    if (!node_) NODELET_FATAL("hsv_ball_detector: %s", error.c_str());
  }

  std::unique_ptr<HsvBallDetectorNode> node_;
};
}  // namespace scene_objects_plugins

PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::HsvBallDetectorNodelet, nodelet::Nodelet)
