#pragma once
// What the rviz rostests share: waiting on a condition while spinning, and driving one panel
// through its test hook (/behavior_panel_test/<name>/command and .../state).

#include <functional>
#include <string>

#include <nlohmann/json.hpp>
#include <ros/ros.h>
#include <std_msgs/String.h>

namespace panel_testing {

inline bool spinUntil(const std::function<bool()>& done, double timeout_s) {
  ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    if (done()) return true;
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

// One panel's test hook: send a command, get the panel's state after it.
class PanelDriver {
 public:
  using json = nlohmann::json;
  explicit PanelDriver(const std::string& topic_name) {
    ros::NodeHandle handle("/behavior_panel_test/" + topic_name);
    commands_ = handle.advertise<std_msgs::String>("command", 10);
    states_ = handle.subscribe<std_msgs::String>("state", 10, [this](const std_msgs::String::ConstPtr& message) {
      json parsed = json::parse(message->data, nullptr, false);
      if (parsed.is_object()) last_ = parsed;
    });
  }
  bool connected() const { return commands_.getNumSubscribers() > 0 && states_.getNumPublishers() > 0; }

  // The state after the command, or null on timeout.
  json send(json command, double timeout_s = 5.0) {
    command["seq"] = ++sequence_;
    std_msgs::String message;
    message.data = command.dump();
    commands_.publish(message);
    int expected = sequence_;
    if (!spinUntil([&] { return last_.is_object() && last_.value("seq", 0) == expected; }, timeout_s)) return nullptr;
    return last_;
  }
  json state() { return send({{"op", "state"}}); }
  // Polls the panel until its state satisfies done.
  json waitFor(const std::function<bool(const json&)>& done, double timeout_s) {
    json state;
    spinUntil(
        [&] {
          state = this->state();
          return state.is_object() && done(state);
        },
        timeout_s);
    return state;
  }

 private:
  ros::Publisher commands_;
  ros::Subscriber states_;
  json last_;
  int sequence_ = 0;
};

}  // namespace panel_testing
