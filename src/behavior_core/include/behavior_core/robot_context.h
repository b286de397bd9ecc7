#pragma once
// What a node executor gets of the robot when it is created, as ros_control's init(hw, nh) and
// nav_core's initialize(name, costmap) hand a plugin its world: the link to the robot (frames,
// whole-body controller), the behavior scene, the robot's mirror table and a log sink. The process
// that hosts the executors builds it (the behavior executor node: ROS; behavior_tool dry-run:
// offline_robot.h; tests: their own) and it outlives every executor. Nothing here is global.
//
// Time is not here: an executor reads it from the ExecutionContext of each call, so every node of
// one tick sees the same instant.

#include <string>

#include "behavior_core/mirror.h"
#include "behavior_core/node_state.h"

namespace behavior_core {

class RobotLink;      // behavior_core/robot_link.h
class BehaviorScene;  // behavior_core/behavior_scene.h

// Where executors' log lines go besides the node's own log ring (rosconsole in the executor node).
class NodeLogSink {
 public:
  virtual ~NodeLogSink() = default;
  virtual void write(LogLevel level, const std::string& node_name, const std::string& text) = 0;
};

struct RobotContext {
  RobotLink& link;
  BehaviorScene& scene;
  const MirrorTable& mirror_table;
  NodeLogSink& log;
};

}  // namespace behavior_core
