#pragma once
// The behavior scene inside the executor's process, fed by the head camera: detections
// (behavior_msgs/DetectionArray, one or more detector topics) are paired with the organized cloud
// of the same image, their masks' centroids go to world through tf2 at the image's time, and the
// scene's objects are published on tf2 as scene/<name> (parts scene/<name>/<part>), stamped with
// the perception they come from. All of it runs on this provider's own callback queue and thread:
// the executor's tick only takes the scene's lock for bookkeeping, never waits on a cloud.

#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <behavior_core/scene_provider.h>
#include <behavior_msgs/DetectionArray.h>
#include <behavior_msgs/EditScene.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include "scene_objects_plugins/plugin_object_type_registry.h"
#include "scene_objects_plugins/scene.h"

namespace scene_objects_plugins {

class RosSceneProvider : public behavior_core::SceneProvider {
 public:
  RosSceneProvider() = default;
  ~RosSceneProvider() override;
  void initialize(const std::string& name, ros::NodeHandle& node_handle) override;
  behavior_core::BehaviorScene& scene() override;

 private:
  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud);
  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info);
  void onDetections(const std::string& detector, const behavior_msgs::DetectionArray::ConstPtr& detections);
  // Pairs waiting detections with their image's cloud; drops those whose cloud never came.
  void processPending();
  // false when tf2 cannot yet place the image: try again with the next cloud.
  bool process(const behavior_msgs::DetectionArray& detections, const sensor_msgs::PointCloud2& cloud);
  void publishFrames(const ros::TimerEvent&);
  void publishStatus(const ros::TimerEvent&);
  void publishState(double now);
  void publishOccupancy();
  bool onEdit(behavior_msgs::EditScene::Request& request, behavior_msgs::EditScene::Response& reply);

  // Declared first: the object types' code lives in the libraries it loaded.
  std::unique_ptr<PluginSceneObjectTypeRegistry> types_;
  std::unique_ptr<Scene> scene_;
  std::string world_frame_ = "world";
  std::size_t min_mask_points_ = 5;
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::NodeHandle> node_handle_;  // on queue_
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> broadcaster_;
  std::vector<ros::Subscriber> subscribers_;
  ros::Publisher status_publisher_, state_publisher_, occupancy_publisher_;
  ros::ServiceServer edit_server_;
  ros::Timer frame_timer_, status_timer_;
  std::deque<sensor_msgs::PointCloud2::ConstPtr> clouds_;        // the last few images'
  std::deque<behavior_msgs::DetectionArray::ConstPtr> pending_;  // waiting for their cloud or tf
  std::map<std::string, ros::Time> published_;                   // frame id -> last stamp sent
  ros::Time world_cloud_stamp_;                                  // of the last cloud handed to the scene
  PinholeIntrinsics intrinsics_;                                 // from camera_info; fx 0 until it arrives
  std::unique_ptr<ros::AsyncSpinner> spinner_;                   // last: stopped first
};

}  // namespace scene_objects_plugins
