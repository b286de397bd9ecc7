#include "camera_publisher.h"

#include <boost/make_shared.hpp>

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>

#include <cstring>

namespace bullet_sim {
namespace {
// An image of the model's size, `bytes_per_pixel` wide, its data still empty; by shared pointer, so
// that a subscriber in the same nodelet manager takes the frame without a copy.
sensor_msgs::ImagePtr emptyImage(const PinholeModel& m, const std::string& frame, const ros::Time& stamp,
                                 const std::string& encoding, int bytes_per_pixel) {
  const auto image = boost::make_shared<sensor_msgs::Image>();
  image->header.stamp = stamp;
  image->header.frame_id = frame;
  image->width = m.width;
  image->height = m.height;
  image->encoding = encoding;
  image->step = bytes_per_pixel * m.width;
  return image;
}

sensor_msgs::CameraInfo cameraInfo(const PinholeModel& m, const std::string& frame, const ros::Time& stamp) {
  sensor_msgs::CameraInfo info;
  info.header.stamp = stamp;
  info.header.frame_id = frame;
  info.width = m.width;
  info.height = m.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {m.fx, 0, m.cx, 0, m.fy, m.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {m.fx, 0, m.cx, 0, 0, m.fy, m.cy, 0, 0, 0, 1, 0};
  return info;
}

sensor_msgs::PointField field(const char* name, uint32_t offset) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = sensor_msgs::PointField::FLOAT32;
  f.count = 1;
  return f;
}
}  // namespace

CameraPublisher::CameraPublisher(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& robot_file)
    : config_(loadCameraConfig(robot_file)), random_(0) {
  ros::NodeHandle cam(pnh, "camera");
  cam.param("enabled", enabled_, true);
  cam.param("rate", config_.rate, config_.rate);
  cam.param("width", config_.width, config_.width);
  cam.param("height", config_.height, config_.height);
  cam.param("detection_latency", latency_, 0.08);
  cam.param("detection_min_pixels", detector_config_.min_pixels, detector_config_.min_pixels);
  cam.param("detection_miss_probability", detector_config_.miss_probability, detector_config_.miss_probability);
  cam.param("detection_false_positive_rate", detector_config_.false_positive_rate,
            detector_config_.false_positive_rate);
  int seed = 0;
  pnh.param("seed", seed, 0);
  random_ = SeededRandom(static_cast<uint32_t>(seed) * 7919u + 1u);
  period_ = 1.0 / config_.rate;
  rasterizer_ = std::make_unique<Rasterizer>(config_.model());
  CameraConfig full = config_;
  full.width = config_.full_res_width;
  full.height = config_.full_res_height;
  full_rasterizer_ = std::make_unique<Rasterizer>(full.model());
  noise_ = std::make_unique<StereoDepthNoise>(config_);  // noise is set at full resolution either way
  ros::NodeHandle head(nh, "head_camera");
  outputs_.advertise(head);
  ros::NodeHandle full_head(head, "full_res");
  full_outputs_.advertise(full_head);
  detections_pub_ = head.advertise<behavior_msgs::DetectionArray>("detections", 5);
  full_res_service_ = head.advertiseService("capture_full_resolution", &CameraPublisher::requestFullResolution, this);
  streaming_service_ = head.advertiseService("set_streaming", &CameraPublisher::setStreaming, this);
  if (enabled_)
    ROS_INFO("sim: head camera %dx%d at %.1f Hz in %s", config_.width, config_.height, config_.rate,
             config_.frame.c_str());
}

void CameraPublisher::ImageOutputs::advertise(ros::NodeHandle& nh) {
  color = nh.advertise<sensor_msgs::Image>("color/image_raw", 2);
  color_info = nh.advertise<sensor_msgs::CameraInfo>("color/camera_info", 2);
  depth = nh.advertise<sensor_msgs::Image>("depth/image_raw", 2);
  depth_info = nh.advertise<sensor_msgs::CameraInfo>("depth/camera_info", 2);
  points = nh.advertise<sensor_msgs::PointCloud2>("points", 2);
}

bool CameraPublisher::requestFullResolution(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  full_res_requested_ = true;
  res.success = enabled_;
  res.message = enabled_ ? "a full-resolution frame follows at the next camera tick on /head_camera/full_res/"
                         : "the head camera is disabled";
  return true;
}

bool CameraPublisher::setStreaming(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  streaming_ = req.data;
  if (!streaming_) pending_detections_.clear();  // a stopped camera sends nothing more
  res.success = enabled_;
  res.message = !enabled_    ? "the head camera is disabled"
                : streaming_ ? "the head camera streams"
                             : "the head camera stopped";
  ROS_WARN_STREAM("sim: " << res.message);
  return true;
}

void CameraPublisher::update(const PhysicsWorld& world, const ros::Time& stamp) {
  if (!streaming_) return;
  while (!pending_detections_.empty() && pending_detections_.front().first <= stamp) {
    detections_pub_.publish(pending_detections_.front().second);
    pending_detections_.pop_front();
  }
  if (!enabled_ || stamp < next_frame_) return;
  next_frame_ = stamp + ros::Duration(period_);
  Eigen::Isometry3d camera_pose;
  if (!world.framePose(config_.frame, camera_pose)) {
    ROS_WARN_ONCE("sim: the robot has no camera frame '%s'; the head camera is off", config_.frame.c_str());
    return;
  }
  items_.clear();
  world.collectRenderItems(items_);
  rasterizer_->render(items_, camera_pose, image_);

  const auto detections = detect(image_, world.instances(), detector_config_, random_);
  behavior_msgs::DetectionArray array;
  array.header.stamp = stamp;
  array.header.frame_id = config_.frame;
  array.image_width = image_.width;
  array.image_height = image_.height;
  for (const auto& d : detections) {
    behavior_msgs::Detection msg;
    msg.class_name = d.class_name;
    msg.confidence = static_cast<float>(d.confidence);
    msg.box.x_offset = d.x;
    msg.box.y_offset = d.y;
    msg.box.width = d.width;
    msg.box.height = d.height;
    msg.mask.header = array.header;
    msg.mask.width = d.width;
    msg.mask.height = d.height;
    msg.mask.encoding = sensor_msgs::image_encodings::MONO8;
    msg.mask.step = d.width;
    msg.mask.data = d.mask;
    array.detections.push_back(std::move(msg));
  }
  pending_detections_.emplace_back(stamp + ros::Duration(latency_), std::move(array));

  noise_->apply(image_.depth, image_.width, image_.height, random_);
  publishImages(image_, rasterizer_->model(), outputs_, stamp, false);
  if (full_res_requested_) {
    full_res_requested_ = false;
    full_rasterizer_->render(items_, camera_pose, full_image_);
    noise_->apply(full_image_.depth, full_image_.width, full_image_.height, random_);
    publishImages(full_image_, full_rasterizer_->model(), full_outputs_, stamp, true);
  }
}

void CameraPublisher::publishImages(const RenderedImage& image, const PinholeModel& m, ImageOutputs& out,
                                    const ros::Time& stamp, bool always) {
  const int n = m.width * m.height;
  if (always || out.color.getNumSubscribers() > 0) {
    const auto color = emptyImage(m, config_.frame, stamp, sensor_msgs::image_encodings::RGB8, 3);
    color->data = image.rgb;
    out.color.publish(color);
  }
  if (always || out.depth.getNumSubscribers() > 0) {
    const auto depth = emptyImage(m, config_.frame, stamp, sensor_msgs::image_encodings::TYPE_32FC1, 4);
    depth->data.resize(4 * n);
    std::memcpy(depth->data.data(), image.depth.data(), 4 * n);
    out.depth.publish(depth);
  }
  const sensor_msgs::CameraInfo info = cameraInfo(m, config_.frame, stamp);
  out.color_info.publish(info);
  out.depth_info.publish(info);
  if (always || out.points.getNumSubscribers() > 0) {
    const auto cloud = boost::make_shared<sensor_msgs::PointCloud2>();  // by pointer, as the images
    cloud->header.stamp = stamp;
    cloud->header.frame_id = config_.frame;
    cloud->width = m.width;
    cloud->height = m.height;
    cloud->fields = {field("x", 0), field("y", 4), field("z", 8), field("rgb", 12)};
    cloud->point_step = 16;
    cloud->row_step = 16 * m.width;
    cloud->is_dense = false;
    cloud->is_bigendian = false;
    cloud->data.resize(16 * n);
    uint8_t* point = cloud->data.data();
    for (int v = 0; v < m.height; ++v)
      for (int u = 0; u < m.width; ++u, point += 16) {
        const int i = v * m.width + u;
        const float z = image.depth[i];
        const float xyz[3] = {static_cast<float>((u - m.cx) / m.fx * z), static_cast<float>((v - m.cy) / m.fy * z),
                              z};  // NaN stays NaN
        const uint32_t rgb =
            (uint32_t(image.rgb[3 * i]) << 16) | (uint32_t(image.rgb[3 * i + 1]) << 8) | uint32_t(image.rgb[3 * i + 2]);
        std::memcpy(point, xyz, 12);
        std::memcpy(point + 12, &rgb, 4);
      }
    out.points.publish(cloud);
  }
}
}  // namespace bullet_sim
