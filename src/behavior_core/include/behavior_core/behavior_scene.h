#pragma once
// The behavior scene as node executors see it: the privileged scene objects behaviors reference by
// name, each a tf2 frame scene/<name>. The scene itself (perception, object types as plugins) lives
// in scene_objects_plugins and fills this interface in; until then a process hosts EmptyScene.

#include <string>
#include <vector>

namespace behavior_core {

class BehaviorScene {
 public:
  virtual ~BehaviorScene() = default;
  // The names of the privileged scene objects, in the scene's order.
  virtual std::vector<std::string> objectNames() const = 0;
  // Whether the named object exists and is fresh; otherwise false with the reason (unknown, stale
  // and for how long).
  virtual bool objectReady(const std::string& name, std::string& reason) const = 0;
};

// A scene with no objects: every reference to one is refused with that reason.
class EmptyScene : public BehaviorScene {
 public:
  std::vector<std::string> objectNames() const override { return {}; }
  bool objectReady(const std::string& name, std::string& reason) const override {
    reason = "the behavior scene has no object '" + name + "' (this process runs no perception)";
    return false;
  }
};

}  // namespace behavior_core
