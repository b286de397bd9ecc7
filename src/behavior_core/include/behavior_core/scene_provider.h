#pragma once
// The pluginlib base class of a behavior scene implementation, so the executor node can host a scene
// loaded by name (~scene_plugin) without behavior_core knowing any scene object type, as
// move_base loads nav_core planners: created, then initialize(name, node_handle), then used.
// The provider owns its perception (subscriptions, threads, tf2 publication) and the scene; the
// scene must stay valid until the provider is destroyed, and must never make a tick wait on
// perception. No ROS header is included here: the node handle is only declared.

#include <string>

#include "behavior_core/behavior_scene.h"

namespace ros {
class NodeHandle;
}

namespace behavior_core {

class SceneProvider {
 public:
  virtual ~SceneProvider() = default;
  // name: the provider's parameter namespace under the executor node (~<name>/...); node_handle:
  // the executor's public handle, for topics. Throws std::runtime_error when it cannot start.
  virtual void initialize(const std::string& name, ros::NodeHandle& node_handle) = 0;
  // What the executors are given; valid after initialize() for the provider's lifetime.
  virtual BehaviorScene& scene() = 0;
};

}  // namespace behavior_core
