// behavior_recorder: records a run for `behavior_cli replay` (launched by executor.launch
// record:=true). One bag, named with its start time, under ~directory: the executor's tree state,
// edits and refusals, its scene state, the controller's commands and status, /tf, /tf_static,
// /joint_states, and the camera at ~camera_rate (Hz), shrunk by ~camera_scale, republished on
// ~camera_out and recorded instead of the full stream. It also follows the executor's tree as a
// watching replica, so the bag holds every node's full payload even when recording starts late.
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosbag/recorder.h>

#include <sensor_msgs/Image.h>

#include "behavior_core/plugin_node_type_registry.h"
#include "behavior_core/ros/graph_queries.h"
#include "behavior_core/ros/operator_replica.h"

namespace {

std::string defaultDirectory() {
  if (const char* ros_home = std::getenv("ROS_HOME"); ros_home && *ros_home)
    return std::string(ros_home) + "/behavior_recordings";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : "/tmp") + "/.ros/behavior_recordings";
}

// Every scale-th pixel of every scale-th row (any encoding with whole-byte pixels).
sensor_msgs::Image shrink(const sensor_msgs::Image& image, int scale) {
  if (scale <= 1 || image.width == 0 || image.height == 0 || image.step % image.width != 0) return image;
  const std::size_t pixel = image.step / image.width;
  sensor_msgs::Image out;
  out.header = image.header;
  out.encoding = image.encoding;
  out.is_bigendian = image.is_bigendian;
  out.width = image.width / scale;
  out.height = image.height / scale;
  out.step = out.width * pixel;
  out.data.resize(static_cast<std::size_t>(out.step) * out.height);
  for (std::uint32_t row = 0; row < out.height; ++row)
    for (std::uint32_t column = 0; column < out.width; ++column)
      std::copy_n(&image.data[row * scale * image.step + column * scale * pixel], pixel,
                  &out.data[row * out.step + column * pixel]);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "behavior_recorder");
  ros::NodeHandle private_handle("~");
  const std::string executor = ros::names::resolve(private_handle.param<std::string>("executor", "/behavior_executor"));
  const std::string directory = private_handle.param<std::string>("directory", "").empty()
                                    ? defaultDirectory()
                                    : private_handle.param<std::string>("directory", "");
  const std::string camera = private_handle.param<std::string>("camera", "/head_camera/color/image_raw");
  const std::string camera_out = private_handle.param<std::string>("camera_out", "/head_camera/recorded/image");
  const double camera_rate = private_handle.param("camera_rate", 2.0);
  const int camera_scale = private_handle.param("camera_scale", 2);
  std::vector<std::string> extra_topics;
  private_handle.getParam("extra_topics", extra_topics);

  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    ROS_FATAL_STREAM("behavior_recorder: cannot create the recordings directory " << directory << ": "
                                                                                  << error.message());
    return 1;
  }

  // The watching replica and the camera run on their own queue; the recorder spins the global one.
  ros::CallbackQueue queue;
  ros::NodeHandle watch_handle;
  watch_handle.setCallbackQueue(&queue);
  ros::Publisher camera_publisher = watch_handle.advertise<sensor_msgs::Image>(camera_out, 2);
  ros::WallTime last_image;
  ros::Subscriber camera_subscriber;
  if (!camera.empty() && camera_rate > 0.0)
    camera_subscriber =
        watch_handle.subscribe<sensor_msgs::Image>(camera, 1, [&](const sensor_msgs::Image::ConstPtr& image) {
          const ros::WallTime now = ros::WallTime::now();
          if ((now - last_image).toSec() < 1.0 / camera_rate) return;
          last_image = now;
          camera_publisher.publish(shrink(*image, camera_scale));
        });
  ros::AsyncSpinner watch_spinner(1, &queue);
  watch_spinner.start();

  rosbag::RecorderOptions options;
  options.prefix = directory + "/behavior";
  options.append_date = true;
  options.quiet = true;
  options.topics = {executor + "/tree_state",
                    executor + "/operator_edits",
                    executor + "/edit_refusals",
                    executor + "/authority_state",
                    executor + "/scene/state",
                    "/wbc/body_part_command",
                    "/wbc/footsteps",
                    "/wbc/stop",
                    "/wbc/command_status",
                    "/tf",
                    "/tf_static",
                    "/joint_states"};
  if (!camera.empty() && camera_rate > 0.0) options.topics.push_back(camera_out);
  options.topics.insert(options.topics.end(), extra_topics.begin(), extra_topics.end());
  for (auto& topic : options.topics) topic = ros::names::resolve(topic);  // the bag names them absolute
  ROS_INFO_STREAM("behavior_recorder: recording " << executor << " to " << directory << "/behavior_<date>.bag");
  rosbag::Recorder recorder(options);
  int status = 0;
  std::thread recording([&] { status = recorder.run(); });
  // The watching replica starts once the bag has subscribed to everything: its request for every
  // node's payload is then answered into the bag, however long the executor has been running.
  const std::string node = ros::this_node::getName();
  while (ros::ok() && !behavior_core::subscribes(node, options.topics.back())) ros::WallDuration(0.05).sleep();
  behavior_core::PluginNodeTypeRegistry registry;
  std::unique_ptr<behavior_core::OperatorReplica> watcher;
  if (ros::ok())
    watcher = std::make_unique<behavior_core::OperatorReplica>(watch_handle, executor, registry, "behavior_recorder");
  recording.join();
  watch_spinner.stop();
  return status;
}
