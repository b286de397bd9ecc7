#include "ros_scene_provider.h"

#include <pthread.h>

#include <algorithm>

#include <sstream>
#include <stdexcept>

#include <geometry_msgs/TransformStamped.h>
#include <behavior_msgs/EditScene.h>
#include <behavior_msgs/SceneState.h>
#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/String.h>
#include <tf2_eigen/tf2_eigen.h>
#include <visualization_msgs/Marker.h>

#include "scene_objects_plugins/scene_image_update.h"

namespace scene_objects_plugins {

namespace {
struct NameThreadCallback : ros::CallbackInterface {
  CallResult call() override {
    pthread_setname_np(pthread_self(), "scene");
    return Success;
  }
};

constexpr std::size_t kCloudsKept = 10;  // 1 s of a 10 Hz camera: detections come 80 ms after their image
constexpr double kPendingLimit = 1.0;    // s a detection array waits for its cloud and tf2
}  // namespace

RosSceneProvider::~RosSceneProvider() {
  if (spinner_) spinner_->stop();
  for (auto& subscriber : subscribers_) subscriber.shutdown();
  frame_timer_.stop();
  status_timer_.stop();
  edit_server_.shutdown();
}

behavior_core::BehaviorScene& RosSceneProvider::scene() {
  if (!scene_) throw std::runtime_error("the scene provider is not initialized");
  return *scene_;
}

void RosSceneProvider::initialize(const std::string& name, ros::NodeHandle& node_handle) {
  ros::NodeHandle params("~" + name);
  types_ = std::make_unique<PluginSceneObjectTypeRegistry>();
  for (const auto& error : types_->loadErrors()) ROS_ERROR_STREAM_NAMED("scene", error);
  PersistentDetectionParams detection;
  params.param("match_distance", detection.match_distance, detection.match_distance);
  params.param("history_window", detection.history_window, detection.history_window);
  params.param("position_alpha", detection.position_alpha, detection.position_alpha);
  params.param("stable_frequency", detection.stable_frequency, detection.stable_frequency);
  params.param("stable_confidence", detection.stable_confidence, detection.stable_confidence);
  int min_points = static_cast<int>(min_mask_points_);
  params.param("min_mask_points", min_points, min_points);
  min_mask_points_ = static_cast<std::size_t>(std::max(1, min_points));
  params.param<std::string>("world_frame", world_frame_, "world");
  double publish_rate = params.param("publish_rate", 20.0);
  std::string cloud_topic = params.param<std::string>("cloud_topic", "/head_camera/points");
  std::vector<std::string> detection_topics{"/head_camera/detections"};
  params.param("detection_topics", detection_topics, detection_topics);

  scene_ = std::make_unique<Scene>(*types_, detection);
  if (params.param("occupancy/enabled", true)) {
    OccupancyParams occupancy;
    params.param("occupancy/resolution", occupancy.resolution, occupancy.resolution);
    params.param("occupancy/max_range", occupancy.max_range, occupancy.max_range);
    params.param("occupancy/pixel_step", occupancy.pixel_step, occupancy.pixel_step);
    params.param("occupancy/clearing_margin", occupancy.clearing_margin, occupancy.clearing_margin);
    params.param("occupancy/keep_radius", occupancy.keep_radius, occupancy.keep_radius);
    occupancy.resolution = std::max(0.01, occupancy.resolution);
    scene_->setOccupancyMap(std::make_shared<OccupancyMap>(occupancy));
    occupancy_publisher_ = params.advertise<visualization_msgs::Marker>("occupancy", 1, true);
  }
  node_handle_ = std::make_unique<ros::NodeHandle>(node_handle);
  node_handle_->setCallbackQueue(&queue_);
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, *node_handle_, true);
  broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  scene_->setFrameLookup([this](const std::string& frame, Eigen::Isometry3d& pose) -> std::string {
    try {
      pose = tf2::transformToEigen(tf_buffer_->lookupTransform(world_frame_, frame, ros::Time(0)));
      return "";
    } catch (const tf2::TransformException& error) {
      return std::string("tf2: ") + error.what();
    }
  });
  subscribers_.push_back(node_handle_->subscribe(cloud_topic, 2, &RosSceneProvider::onCloud, this));
  const std::string camera_info_topic =
      params.param<std::string>("camera_info_topic", "/head_camera/color/camera_info");
  subscribers_.push_back(node_handle_->subscribe(camera_info_topic, 1, &RosSceneProvider::onCameraInfo, this));
  for (const auto& topic : detection_topics) {
    scene_->declareDetector(topic);
    subscribers_.push_back(node_handle_->subscribe<behavior_msgs::DetectionArray>(
        topic, 10,
        [this, topic](const behavior_msgs::DetectionArray::ConstPtr& detections) { onDetections(topic, detections); }));
  }
  status_publisher_ = params.advertise<std_msgs::String>("status", 1, true);
  state_publisher_ = params.advertise<behavior_msgs::SceneState>("state", 1, true);
  // Operators' edits are served on the scene's thread, beside perception, never on the tick's.
  ros::NodeHandle edits("~" + name);
  edits.setCallbackQueue(&queue_);
  edit_server_ = edits.advertiseService("edit", &RosSceneProvider::onEdit, this);
  frame_timer_ = node_handle_->createTimer(ros::Duration(1.0 / std::max(1.0, publish_rate)),
                                           &RosSceneProvider::publishFrames, this);
  status_timer_ = node_handle_->createTimer(ros::Duration(0.5), &RosSceneProvider::publishStatus, this);
  // The perception thread carries a name, so its share of a core can be read from /proc
  // (task/<tid>/comm is "scene"; scripts/bench/scene_cpu_share.py).
  queue_.addCallback(boost::make_shared<NameThreadCallback>());
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
  std::ostringstream topics;
  for (const auto& topic : detection_topics) topics << " " << topic;
  ROS_INFO_STREAM_NAMED("scene", "behavior scene: detections from" << topics.str() << ", cloud " << cloud_topic
                                                                   << ", object types " << types_->knownTypesText()
                                                                   << ", frames scene/<name> in " << world_frame_);
}

void RosSceneProvider::onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud) {
  clouds_.push_back(cloud);
  while (clouds_.size() > kCloudsKept) clouds_.pop_front();
  processPending();
}

void RosSceneProvider::onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info) {
  intrinsics_ = {info->K[0], info->K[4], info->K[2], info->K[5]};
}

// A detector operators disabled is not listened to; one with a confidence floor loses what is below.
void RosSceneProvider::onDetections(const std::string& detector,
                                    const behavior_msgs::DetectionArray::ConstPtr& detections) {
  const Scene::DetectorSettings settings = scene_->detectorSettings(detector);
  if (!settings.enabled) return;
  if (settings.min_confidence > 0.0) {
    auto kept = boost::make_shared<behavior_msgs::DetectionArray>(*detections);
    auto& list = kept->detections;
    list.erase(
        std::remove_if(list.begin(), list.end(),
                       [&](const behavior_msgs::Detection& d) { return d.confidence < settings.min_confidence; }),
        list.end());
    pending_.push_back(kept);
  } else {
    pending_.push_back(detections);
  }
  processPending();
}

void RosSceneProvider::processPending() {
  const ros::Time newest = clouds_.empty() ? ros::Time(0) : clouds_.back()->header.stamp;
  for (auto it = pending_.begin(); it != pending_.end();) {
    const auto& detections = **it;
    const sensor_msgs::PointCloud2* cloud = nullptr;
    for (const auto& candidate : clouds_) {
      if (candidate->header.stamp == detections.header.stamp) cloud = candidate.get();
    }
    bool done = cloud != nullptr && process(detections, *cloud);
    if (!done && (newest - detections.header.stamp).toSec() > kPendingLimit) {
      ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "scene",
                                     "dropped detections at "
                                         << detections.header.stamp << ": "
                                         << (cloud ? "tf2 cannot place the image" : "no cloud of that image"));
      done = true;
    }
    it = done ? pending_.erase(it) : std::next(it);
  }
}

bool RosSceneProvider::process(const behavior_msgs::DetectionArray& detections,
                               const sensor_msgs::PointCloud2& cloud_message) {
  geometry_msgs::TransformStamped camera;
  try {
    camera = tf_buffer_->lookupTransform(world_frame_, cloud_message.header.frame_id, cloud_message.header.stamp);
  } catch (const tf2::TransformException&) {
    return false;
  }
  SceneImageInput input;
  input.detections = &detections;
  input.cloud = &cloud_message;
  input.camera_in_world = tf2::transformToEigen(camera);
  input.intrinsics = intrinsics_;
  // Several detectors share an image: its cloud goes to world once.
  input.new_cloud = cloud_message.header.stamp != world_cloud_stamp_;
  input.min_mask_points = min_mask_points_;
  input.now = ros::Time::now().toSec();
  const SceneImageResult result = updateSceneFromImage(*scene_, input);
  if (!result.cloud_error.empty()) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "scene", "cloud unusable: " << result.cloud_error);
  } else {
    world_cloud_stamp_ = cloud_message.header.stamp;
  }
  if (result.without_centroid > 0)
    ROS_DEBUG_STREAM_NAMED("scene", result.without_centroid << " detections without centroid: " << result.first_reason);
  return true;
}

void RosSceneProvider::publishFrames(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  scene_->refresh(now.toSec());
  const auto frames = scene_->frames();
  std::map<std::string, Eigen::Isometry3d> own;  // object -> its own frame, parent of its parts
  for (const auto& frame : frames) {
    if (frame.part.empty()) own[frame.object] = frame.pose_in_world;
  }
  std::vector<geometry_msgs::TransformStamped> transforms;
  for (const auto& frame : frames) {
    // Live frames carry the stamp of their perception, sent once; a frozen frame is asserted now.
    const ros::Time stamp = frame.frozen ? now : ros::Time(frame.stamp);
    const std::string id = sceneFrameId(frame.object, frame.part);
    auto& last = published_[id];
    if (stamp <= last) continue;
    last = stamp;
    geometry_msgs::TransformStamped transform;
    if (frame.part.empty() || !own.count(frame.object)) {
      transform = tf2::eigenToTransform(frame.pose_in_world);
      transform.header.frame_id = world_frame_;
    } else {
      transform = tf2::eigenToTransform(own[frame.object].inverse() * frame.pose_in_world);
      transform.header.frame_id = sceneFrameId(frame.object);
    }
    transform.header.stamp = stamp;
    transform.child_frame_id = id;
    transforms.push_back(transform);
  }
  if (!transforms.empty()) broadcaster_->sendTransform(transforms);
}

// A line per object and per persistent detection, for operators and tests: what the scene holds.
void RosSceneProvider::publishStatus(const ros::TimerEvent&) {
  const double now = ros::Time::now().toSec();
  std::ostringstream text;
  for (const auto& name : scene_->objectNames()) {
    std::string reason;
    text << "object " << name << ": " << (scene_->objectReady(name, now, reason) ? "ready" : reason) << "\n";
  }
  for (const auto& d : scene_->persistentDetections(now)) {
    const auto& p = d.detection.position;
    text << "detection #" << d.detection.id << " " << d.detection.class_name << (d.stable ? " stable" : " unstable")
         << " at (" << p.x() << ", " << p.y() << ", " << p.z() << ")\n";
  }
  std_msgs::String message;
  message.data = text.str();
  status_publisher_.publish(message);
  publishState(now);
  publishOccupancy();
}

// The occupied voxels as one cube list for rviz (octomap_msgs is not in this distribution).
void RosSceneProvider::publishOccupancy() {
  const auto map = scene_->occupancyMap();
  if (!map || occupancy_publisher_.getNumSubscribers() == 0) return;
  visualization_msgs::Marker marker;
  marker.header.frame_id = world_frame_;
  marker.header.stamp = ros::Time::now();
  marker.ns = "occupancy";
  marker.type = visualization_msgs::Marker::CUBE_LIST;
  marker.pose.orientation.w = 1.0;
  marker.scale.x = marker.scale.y = marker.scale.z = map->params().resolution;
  marker.color.r = 0.9f, marker.color.g = 0.4f, marker.color.b = 0.1f, marker.color.a = 0.6f;
  for (const auto& voxel : map->occupiedVoxels()) marker.points.push_back(tf2::toMsg(voxel.center));
  occupancy_publisher_.publish(marker);
}

bool RosSceneProvider::onEdit(behavior_msgs::EditScene::Request& request, behavior_msgs::EditScene::Response& reply) {
  const double now = ros::Time::now().toSec();
  const std::string& name = request.object_name;
  std::string error;
  if (request.operation == "setup")
    error = scene_->setupObject(request.object_type, name, request.fields_json, now);
  else if (request.operation == "freeze" || request.operation == "unfreeze")
    error = scene_->setObjectFrozen(name, request.operation == "freeze", now);
  else if (request.operation == "delete")
    error = scene_->deleteObject(name);
  else if (request.operation == "clear")
    error = scene_->clearObjects();
  else
    error = "unknown scene edit '" + request.operation + "' (known: setup, freeze, unfreeze, delete, clear)";
  reply.success = error.empty();
  reply.message = error.empty() ? request.operation + (name.empty() ? "" : " '" + name + "'") + ": done" : error;
  if (error.empty()) {
    ROS_INFO_STREAM_NAMED("scene", "operator edit: " << reply.message);
    publishState(now);  // operators see the result at once, not at the next status period
  } else {
    ROS_WARN_STREAM_NAMED("scene", "operator edit refused: " << error);
  }
  return true;
}

// The same, structured, for the operator's views (scene overlay, scene panel).
void RosSceneProvider::publishState(double now) {
  behavior_msgs::SceneState state;
  state.header.stamp = ros::Time(now);
  state.header.frame_id = world_frame_;
  const double window = scene_->detectionParams().history_window;
  for (const auto& d : scene_->persistentDetections(now)) {
    behavior_msgs::SceneDetection detection;
    detection.id = d.detection.id;
    detection.class_name = d.detection.class_name;
    detection.stable = d.stable;
    detection.confidence = static_cast<float>(d.detection.meanConfidence(now, window));
    detection.frequency = static_cast<float>(d.detection.frequency(now, window));
    detection.age = now - d.detection.first_seen;
    detection.last_seen_age = now - d.detection.last_seen;
    detection.position = tf2::toMsg(d.detection.position);
    state.detections.push_back(detection);
  }
  for (const auto& o : scene_->objectStatuses(now)) {
    behavior_msgs::SceneObjectStatus object;
    object.name = o.name;
    object.type = o.type;
    object.frame_id = sceneFrameId(o.name);
    object.frozen = o.frozen;
    object.ready = o.ready;
    object.reason = o.reason;
    object.summary = o.summary;
    object.age = o.stamp > 0.0 ? now - o.stamp : -1.0;
    state.objects.push_back(object);
  }
  state_publisher_.publish(state);
}

}  // namespace scene_objects_plugins

PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::RosSceneProvider, behavior_core::SceneProvider)
