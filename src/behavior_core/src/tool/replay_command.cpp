#include "replay_command.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <ros/ros.h>
#include <ros/topic.h>

#include <behavior_msgs/ReplayControl.h>

#include "behavior_core/plugin_node_type_registry.h"
#include "behavior_core/ros/replay_player.h"

namespace behavior_core {

namespace {

int replayUsage() {
  std::cerr << "usage: behavior_cli replay BAG [--rate R] [--start T] [--paused] [--ns NS]\n"
               "       behavior_cli replay-control [--ns NS] status | play | pause | step | back | seek T | rate R\n"
               "The replay is read-only; follow it with behavior_cli --executor NS/<executor> tree, or the panel.\n";
  return 2;
}

bool parseNumber(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0';
}

std::string describe(const behavior_msgs::ReplayStatus& status) {
  char text[256];
  std::snprintf(text, sizeof(text), "%s %.3f / %.3f s, rate %.2f, tree change %u of %u (%s)",
                status.playing ? "playing" : "paused", status.time, status.duration, status.rate,
                status.tree_change_index, status.tree_changes, status.bag.c_str());
  return text;
}

int play(const std::vector<std::string>& args) {
  if (args.size() < 2) return replayUsage();
  ReplayPlayer::Options options;
  std::string bag;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool has_value = i + 1 < args.size();
    if (arg == "--paused") {
      options.paused = true;
    } else if ((arg == "--rate" || arg == "--start") && has_value) {
      if (!parseNumber(args[++i], arg == "--rate" ? options.rate : options.start)) {
        std::cerr << "error: " << arg << " needs a number, not '" << args[i] << "'\n";
        return 2;
      }
    } else if (arg == "--ns" && has_value) {
      options.ns = args[++i];
    } else if (bag.empty() && arg.rfind("--", 0) != 0) {
      bag = arg;
    } else {
      return replayUsage();
    }
  }
  if (bag.empty()) return replayUsage();
  ros::NodeHandle handle;
  PluginNodeTypeRegistry registry;
  std::unique_ptr<ReplayPlayer> player;
  try {
    player = std::make_unique<ReplayPlayer>(handle, bag, registry, options);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  const auto& run = player->run();
  std::printf("replaying %s (%.3f s, %zu tree-state changes of %s) read-only under %s%s; control: %s/control\n",
              bag.c_str(), player->timeline().duration(), player->timeline().changeTimes().size(),
              run.executor().c_str(), options.ns.c_str(), run.executor().c_str(), options.ns.c_str());
  std::fflush(stdout);
  ros::spin();
  return 0;
}

int control(const std::vector<std::string>& args) {
  ros::NodeHandle handle;  // held: the node shuts down when its last handle goes
  std::string ns = "/replay";
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (rest.size() >= 2 && rest[0] == "--ns") {
    ns = rest[1];
    rest.erase(rest.begin(), rest.begin() + 2);
  }
  using Request = behavior_msgs::ReplayControl::Request;
  behavior_msgs::ReplayControl service;
  const std::string action = rest.empty() ? "status" : rest[0];
  double value = 0.0;
  const bool has_value = rest.size() == 2 && parseNumber(rest[1], value);
  if (action == "play" && rest.size() == 1) {
    service.request.action = Request::PLAY;
  } else if ((action == "pause" || action == "status") && rest.size() <= 1) {
    service.request.action = Request::PAUSE;
  } else if (action == "step" && rest.size() == 1) {
    service.request.action = Request::STEP;
  } else if (action == "back" && rest.size() == 1) {
    service.request.action = Request::STEP_BACK;
  } else if (action == "seek" && has_value) {
    service.request.action = Request::SEEK;
    service.request.time = value;
  } else if (action == "rate" && has_value) {
    service.request.action = Request::SET_RATE;
    service.request.rate = value;
  } else {
    return replayUsage();
  }
  if (action == "status") {
    auto status = ros::topic::waitForMessage<behavior_msgs::ReplayStatus>(ns + "/status", ros::Duration(5.0));
    if (!status) {
      std::cerr << "error: no replay status on " << ns << "/status within 5 s (is behavior_cli replay running?)\n";
      return 1;
    }
    std::cout << describe(*status) << "\n";
    return 0;
  }
  ros::ServiceClient client = handle.serviceClient<behavior_msgs::ReplayControl>(ns + "/control");
  if (!client.waitForExistence(ros::Duration(5.0)) || !client.call(service)) {
    std::cerr << "error: no replay answers on " << ns << "/control (is behavior_cli replay running?)\n";
    return 1;
  }
  if (!service.response.success) {
    std::cerr << "error: " << service.response.message << "\n";
    return 1;
  }
  std::cout << describe(service.response.status) << "\n";
  return 0;
}

}  // namespace

int replayCommand(const std::vector<std::string>& args) {
  if (args.empty()) return replayUsage();
  return args[0] == "replay" ? play(args) : control(args);
}

}  // namespace behavior_core
