#pragma once
// The behavior scene as node executors see it: the privileged scene objects behaviors reference by
// name, each a tf2 frame scene/<name>, and the scene actions that manage them. The scene itself
// (perception, object types as plugins) lives in scene_objects_plugins and is loaded by name
// through a SceneProvider (scene_provider.h); a process without one hosts EmptyScene.
//
// Object definitions cross this interface as JSON text, so behavior_core knows no object type.
// Times are seconds on the executor's clock (ExecutionContext::now()).

#include <string>
#include <vector>

namespace behavior_core {

class BehaviorScene {
 public:
  virtual ~BehaviorScene() = default;
  // The names of the privileged scene objects, in the scene's order.
  virtual std::vector<std::string> objectNames() const = 0;
  // Whether the named object exists and is fresh at now; otherwise false with the reason (unknown,
  // no frame yet, stale and for how long).
  virtual bool objectReady(const std::string& name, double now, std::string& reason) const = 0;

  // Scene actions. Each returns "" when done, else the reason, and then nothing changed.
  // Creates (or replaces) the object `name` of `type`; fields_json is a JSON object of its fields.
  virtual std::string setupObject(const std::string& type, const std::string& name, const std::string& fields_json,
                                  double now) = 0;
  // A frozen object keeps its frames as they are and never goes stale.
  virtual std::string setObjectFrozen(const std::string& name, bool frozen, double now) = 0;
  virtual std::string deleteObject(const std::string& name) = 0;
  virtual std::string clearObjects() = 0;
};

// A scene with no objects: every reference to one and every scene action is refused with that reason.
class EmptyScene : public BehaviorScene {
 public:
  std::vector<std::string> objectNames() const override { return {}; }
  bool objectReady(const std::string& name, double, std::string& reason) const override {
    reason = "the behavior scene has no object '" + name + "'" + kNoPerception;
    return false;
  }
  std::string setupObject(const std::string&, const std::string& name, const std::string&, double) override {
    return "cannot set up '" + name + "'" + kNoPerception;
  }
  std::string setObjectFrozen(const std::string& name, bool, double) override {
    return "no object '" + name + "' to freeze" + kNoPerception;
  }
  std::string deleteObject(const std::string& name) override { return "no object '" + name + "'" + kNoPerception; }
  std::string clearObjects() override { return ""; }  // already clear

 private:
  static constexpr const char* kNoPerception = " (this process runs no perception)";
};

}  // namespace behavior_core
