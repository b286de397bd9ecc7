#pragma once
// behavior_cli replay BAG [--rate R] [--start T] [--paused] [--ns NS]: plays a recorded run back,
//   read-only, under NS (default /replay) until interrupted.
// behavior_cli replay-control [--ns NS] status | play | pause | step | back | seek T | rate R
#include <string>
#include <vector>

namespace behavior_core {

// args[0] is "replay" or "replay-control"; returns the exit status.
int replayCommand(const std::vector<std::string>& args);

}  // namespace behavior_core
