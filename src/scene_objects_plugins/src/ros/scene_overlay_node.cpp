// scene_overlay: the operator's first-person view (scene_overlay.h) as a ROS node. Subscribes the
// color image and its camera_info, every detector's DetectionArray and the behavior scene's state
// (behavior_msgs/SceneState); publishes `overlay` (sensor_msgs/Image, bgr8, the image's header)
// once every detector has reported on that image, or ~max_wait s after it came. Scene object frames
// and persistent detections are placed in the image through tf2 at the image's time, and so is the
// action the operator selected in a behavior panel (its markers on selected_goal_topic).
// Parameters (private): image_topic, camera_info_topic, detection_topics (list), scene_state_topic,
// selected_goal_topic, world_frame, max_wait (s), axis_length (m), tint (0..1).
#include <deque>
#include <set>
#include <utility>

#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>

#include <opencv2/imgproc.hpp>

#include <behavior_msgs/DetectionArray.h>
#include <behavior_msgs/SceneState.h>
#include <visualization_msgs/MarkerArray.h>

#include "scene_objects_plugins/scene_overlay.h"
#include "scene_objects_plugins/selected_goal_markers.h"

namespace scene_objects_plugins {
namespace {

struct PendingImage {
  sensor_msgs::ImageConstPtr image;
  ros::WallTime arrived;
  std::vector<behavior_msgs::DetectionArray::ConstPtr> detections;
  std::set<std::string> reported;  // detection topics heard for this image
};

class SceneOverlayNode {
 public:
  explicit SceneOverlayNode(ros::NodeHandle& params) : listener_(tf_buffer_) {
    ros::NodeHandle nh;
    params.param<std::string>("world_frame", world_frame_, "world");
    params.param("max_wait", max_wait_, 0.5);
    params.param("axis_length", axis_length_, 0.1);
    params.param("tint", tint_, 0.45);
    std::vector<std::string> topics{"/head_camera/detections"};
    params.param("detection_topics", topics, topics);
    for (const auto& topic : topics) {
      const std::string resolved = ros::names::resolve(topic);
      subscribers_.push_back(nh.subscribe<behavior_msgs::DetectionArray>(
          resolved, 10,
          [this, resolved](const behavior_msgs::DetectionArray::ConstPtr& d) { onDetections(resolved, d); }));
      topics_.insert(resolved);
    }
    subscribers_.push_back(nh.subscribe(params.param<std::string>("image_topic", "/head_camera/color/image_raw"), 2,
                                        &SceneOverlayNode::onImage, this));
    subscribers_.push_back(
        nh.subscribe(params.param<std::string>("camera_info_topic", "/head_camera/color/camera_info"), 1,
                     &SceneOverlayNode::onCameraInfo, this));
    subscribers_.push_back(
        nh.subscribe(params.param<std::string>("scene_state_topic", "/behavior_executor/scene/state"), 1,
                     &SceneOverlayNode::onSceneState, this));
    subscribers_.push_back(nh.subscribe<visualization_msgs::MarkerArray>(
        params.param<std::string>("selected_goal_topic", "/behavior_selected_goal"), 5,
        [this](const visualization_msgs::MarkerArray::ConstPtr& update) { selected_goal_.apply(*update); }));
    publisher_ = nh.advertise<sensor_msgs::Image>("overlay", 2);
    flush_timer_ = nh.createWallTimer(ros::WallDuration(0.05), [this](const ros::WallTimerEvent&) { flush(); });
  }

 private:
  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info) {
    camera_ = {info->K[0], info->K[4], info->K[2], info->K[5]};
  }
  void onSceneState(const behavior_msgs::SceneState::ConstPtr& state) { state_ = state; }

  void onImage(const sensor_msgs::ImageConstPtr& image) {
    pending_.push_back({image, ros::WallTime::now(), {}, {}});
    while (pending_.size() > 10) publishFront();
  }

  // topic: the resolved name it came on.
  void onDetections(const std::string& topic, const behavior_msgs::DetectionArray::ConstPtr& detections) {
    for (auto& pending : pending_) {
      if (pending.image->header.stamp != detections->header.stamp) continue;
      pending.detections.push_back(detections);
      pending.reported.insert(topic);
    }
    flush();
  }

  // Publishes, oldest first, the images every detector reported on or that waited long enough.
  void flush() {
    while (!pending_.empty()) {
      const PendingImage& front = pending_.front();
      const bool complete = front.reported.size() >= topics_.size();
      if (!complete && (ros::WallTime::now() - front.arrived).toSec() < max_wait_) return;
      publishFront();
    }
  }

  void publishFront() {
    const PendingImage pending = std::move(pending_.front());
    pending_.pop_front();
    const sensor_msgs::Image& in = *pending.image;
    namespace enc = sensor_msgs::image_encodings;
    if ((in.encoding != enc::RGB8 && in.encoding != enc::BGR8) || in.step < in.width * 3 ||
        in.data.size() < std::size_t(in.step) * in.height) {
      ROS_ERROR_THROTTLE(5.0, "scene_overlay: image encoding '%s' (%ux%u, step %u): needs rgb8 or bgr8",
                         in.encoding.c_str(), in.width, in.height, in.step);
      return;
    }
    const cv::Mat wrapped(in.height, in.width, CV_8UC3, const_cast<std::uint8_t*>(in.data.data()), in.step);
    auto out = boost::make_shared<sensor_msgs::Image>();
    out->header = in.header;
    out->encoding = enc::BGR8;
    out->height = in.height;
    out->width = in.width;
    out->step = in.width * 3;
    out->data.resize(std::size_t(out->step) * out->height);
    cv::Mat image(in.height, in.width, CV_8UC3, out->data.data(), out->step);
    if (in.encoding == enc::RGB8)
      cv::cvtColor(wrapped, image, cv::COLOR_RGB2BGR);
    else
      wrapped.copyTo(image);
    drawSceneOverlay(content(pending), image);
    publisher_.publish(out);
  }

  OverlayContent content(const PendingImage& pending) const {
    OverlayContent content;
    content.camera = camera_;
    content.axis_length = axis_length_;
    content.tint = tint_;
    for (const auto& array : pending.detections)
      for (const auto& d : array->detections) {
        OverlayDetection detection;
        detection.class_name = d.class_name;
        detection.confidence = d.confidence;
        detection.box = cv::Rect(d.box.x_offset, d.box.y_offset, d.box.width, d.box.height);
        if (d.mask.encoding == sensor_msgs::image_encodings::MONO8 && d.mask.width == d.box.width &&
            d.mask.height == d.box.height && d.mask.data.size() >= std::size_t(d.mask.step) * d.mask.height)
          detection.mask =
              cv::Mat(d.mask.height, d.mask.width, CV_8UC1, const_cast<std::uint8_t*>(d.mask.data.data()), d.mask.step);
        content.detections.push_back(detection);
      }
    const std::string& camera_frame = pending.image->header.frame_id;
    content.goal = selected_goal_.parts([&](const std::string& frame, Eigen::Isometry3d& frame_in_camera) {
      return lookup(camera_frame, frame, pending.image->header.stamp, frame_in_camera);
    });
    Eigen::Isometry3d world_in_camera;
    if (!state_ || !lookup(camera_frame, world_frame_, pending.image->header.stamp, world_in_camera)) return content;
    for (const auto& d : state_->detections) {
      OverlayTrack track;
      track.label = "#" + std::to_string(d.id);
      Eigen::Vector3d position;
      tf2::fromMsg(d.position, position);
      track.position_in_camera = world_in_camera * position;
      track.stable = d.stable;
      content.tracks.push_back(track);
    }
    for (const auto& o : state_->objects) {
      OverlayFrame frame;
      frame.name = o.name;
      frame.frozen = o.frozen;
      frame.ready = o.ready;
      Eigen::Isometry3d object_in_world;
      if (!lookup(world_frame_, o.frame_id, ros::Time(0), object_in_world)) continue;
      frame.pose_in_camera = world_in_camera * object_in_world;
      content.frames.push_back(frame);
    }
    return content;
  }

  // target <- source at stamp, else the latest; false when tf2 has neither.
  bool lookup(const std::string& target, const std::string& source, const ros::Time& stamp,
              Eigen::Isometry3d& pose) const {
    for (const ros::Time& at : {stamp, ros::Time(0)}) {
      try {
        pose = tf2::transformToEigen(tf_buffer_.lookupTransform(target, source, at));
        return true;
      } catch (const tf2::TransformException&) {}
    }
    return false;
  }

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener listener_;
  std::string world_frame_;
  double max_wait_ = 0.5, axis_length_ = 0.1, tint_ = 0.45;
  PinholeIntrinsics camera_;
  behavior_msgs::SceneState::ConstPtr state_;
  SelectedGoalMarkers selected_goal_;
  std::set<std::string> topics_;
  std::deque<PendingImage> pending_;
  std::vector<ros::Subscriber> subscribers_;
  ros::Publisher publisher_;
  ros::WallTimer flush_timer_;
};

}  // namespace
}  // namespace scene_objects_plugins

int main(int argc, char** argv) {
  ros::init(argc, argv, "scene_overlay");
  ros::NodeHandle params("~");
  scene_objects_plugins::SceneOverlayNode node(params);
  ros::spin();
  return 0;
}
