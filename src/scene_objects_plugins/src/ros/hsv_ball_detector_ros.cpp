#include "hsv_ball_detector_ros.h"

#include <sensor_msgs/image_encodings.h>

#include <behavior_msgs/DetectionArray.h>

namespace scene_objects_plugins {
namespace {

// [min, max] from a two-number list; "" or the reason.
std::string readRange(XmlRpc::XmlRpcValue& entry, const char* key, int& lo, int& hi) {
  if (!entry.hasMember(key)) return "";
  XmlRpc::XmlRpcValue& range = entry[key];
  if (range.getType() != XmlRpc::XmlRpcValue::TypeArray || range.size() != 2 ||
      range[0].getType() != XmlRpc::XmlRpcValue::TypeInt || range[1].getType() != XmlRpc::XmlRpcValue::TypeInt)
    return std::string(key) + " is not a list of two integers";
  lo = static_cast<int>(range[0]);
  hi = static_cast<int>(range[1]);
  return "";
}

// The configuration from the private parameters; "" or the reason, naming the entry.
std::string readConfig(ros::NodeHandle& params, HsvBallDetectorConfig& config) {
  config = defaultHsvBallDetectorConfig();
  params.param("class_prefix", config.class_prefix, config.class_prefix);
  params.param("min_area_px", config.min_area_px, config.min_area_px);
  params.param("max_area_px", config.max_area_px, config.max_area_px);
  params.param("min_circle_fill", config.min_circle_fill, config.min_circle_fill);
  params.param("min_box_fill", config.min_box_fill, config.min_box_fill);
  params.param("max_box_fill", config.max_box_fill, config.max_box_fill);
  params.param("max_aspect", config.max_aspect, config.max_aspect);
  params.param("opening_px", config.opening_px, config.opening_px);
  XmlRpc::XmlRpcValue colors;
  if (params.getParam("colors", colors)) {
    if (colors.getType() != XmlRpc::XmlRpcValue::TypeArray) return "~colors is not a list";
    config.colors.clear();
    for (int i = 0; i < colors.size(); ++i) {
      const std::string where = "~colors[" + std::to_string(i) + "]: ";
      XmlRpc::XmlRpcValue& entry = colors[i];
      if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct || !entry.hasMember("color") ||
          entry["color"].getType() != XmlRpc::XmlRpcValue::TypeString)
        return where + "needs a color name";
      HsvColorRange range;
      range.color = static_cast<std::string>(entry["color"]);
      for (const auto& error : {readRange(entry, "hue", range.hue_min, range.hue_max),
                                readRange(entry, "saturation", range.saturation_min, range.saturation_max),
                                readRange(entry, "value", range.value_min, range.value_max)})
        if (!error.empty()) return where + error;
      config.colors.push_back(range);
    }
  }
  return validateConfig(config);
}

}  // namespace

std::unique_ptr<HsvBallDetectorNode> HsvBallDetectorNode::create(ros::NodeHandle& nh, ros::NodeHandle& params,
                                                                 std::string* error) {
  HsvBallDetectorConfig config;
  *error = readConfig(params, config);
  if (!error->empty()) return nullptr;
  std::unique_ptr<HsvBallDetectorNode> node(new HsvBallDetectorNode(nh, config));
  std::string colors;
  for (const auto& c : config.colors) colors += (colors.empty() ? "" : ", ") + c.color;
  ROS_INFO("hsv_ball_detector: %s balls (%s) from %s", config.class_prefix.c_str(), colors.c_str(),
           nh.resolveName("image").c_str());
  return node;
}

HsvBallDetectorNode::HsvBallDetectorNode(ros::NodeHandle& nh, const HsvBallDetectorConfig& config) : config_(config) {
  publisher_ = nh.advertise<behavior_msgs::DetectionArray>("detections", 5);
  subscriber_ = nh.subscribe("image", 2, &HsvBallDetectorNode::onImage, this);
}

void HsvBallDetectorNode::onImage(const sensor_msgs::ImageConstPtr& image) {
  namespace enc = sensor_msgs::image_encodings;
  const bool bgr = image->encoding == enc::BGR8;
  if (!bgr && image->encoding != enc::RGB8) {
    ROS_ERROR_THROTTLE(5.0, "hsv_ball_detector: %s has encoding '%s', needs rgb8 or bgr8",
                       subscriber_.getTopic().c_str(), image->encoding.c_str());
    return;
  }
  if (image->step < image->width * 3 || image->data.size() < std::size_t(image->step) * image->height) {
    ROS_ERROR_THROTTLE(5.0, "hsv_ball_detector: %s: a %ux%u image with step %u holds %zu bytes",
                       subscriber_.getTopic().c_str(), image->width, image->height, image->step, image->data.size());
    return;
  }
  const cv::Mat view(static_cast<int>(image->height), static_cast<int>(image->width), CV_8UC3,
                     const_cast<std::uint8_t*>(image->data.data()), image->step);
  behavior_msgs::DetectionArray out;
  out.header = image->header;
  out.image_width = image->width;
  out.image_height = image->height;
  for (const auto& ball : detectColorBalls(view, bgr, config_)) {
    behavior_msgs::Detection d;
    d.class_name = ball.class_name;
    d.confidence = static_cast<float>(ball.confidence);
    d.box.x_offset = ball.box.x;
    d.box.y_offset = ball.box.y;
    d.box.width = ball.box.width;
    d.box.height = ball.box.height;
    d.mask.header = image->header;
    d.mask.width = ball.box.width;
    d.mask.height = ball.box.height;
    d.mask.encoding = enc::MONO8;
    d.mask.step = ball.box.width;
    d.mask.data.assign(ball.mask.datastart, ball.mask.dataend);  // box-sized and continuous
    out.detections.push_back(std::move(d));
  }
  publisher_.publish(out);
}

}  // namespace scene_objects_plugins
