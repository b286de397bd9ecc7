#pragma once
// The behavior scene as node executors see it: the privileged scene objects behaviors reference by
// name, each a tf2 frame scene/<name>, and the scene actions that manage them. The scene itself
// (perception, object types as plugins) lives in scene_objects_plugins and is loaded by name
// through a SceneProvider (scene_provider.h); a process without one hosts EmptyScene.
//
// Object definitions cross this interface as JSON text, so behavior_core knows no object type.
// Times are seconds on the executor's clock (ExecutionContext::now()).

#include <cstddef>
#include <string>
#include <vector>

namespace behavior_core {

// A shape posed in a frame (a scene object's, a hand's), for counting the camera's depth points
// inside it: the semantic-free check of the paper's reactive behaviors.
struct ShapeQuery {
  std::string shape = "sphere";  // sphere | capsule (its segment along the pose's z) | box
  std::string frame;             // the pose's parent frame
  double x = 0.0, y = 0.0, z = 0.0, roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;
  double radius = 0.1, length = 0.0;                // sphere, capsule
  double size_x = 0.2, size_y = 0.2, size_z = 0.2;  // box, full extents
  double max_age = 1.0;                             // s: an older cloud is refused as stale
};

struct ShapeQueryResult {
  std::size_t points = 0;
  bool has_color = false;                           // the cloud carried colors and points > 0
  double hue = 0.0, saturation = 0.0, value = 0.0;  // mean color, OpenCV's HSV scale (hue 0..179)
  double stamp = 0.0;                               // of the cloud counted
};

struct OccupancyQueryResult {
  std::size_t occupied = 0;                      // occupied voxels whose centers lie in the shape
  double first_x = 0, first_y = 0, first_z = 0;  // one of them, world, when occupied > 0
  double stamp = 0.0;                            // of the newest cloud in the map
};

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
  // The persistent detections' parameters from a JSON object with any of match_distance,
  // history_window, position_alpha, stable_frequency, stable_confidence.
  virtual std::string configureDetections(const std::string&) {
    return "cannot configure detections: this scene tracks none";
  }
  // A detector's settings, by its name (its topic), from a JSON object with any of enabled (bool)
  // and min_confidence (0 to 1: its detections below it are dropped).
  virtual std::string configureDetector(const std::string& detector, const std::string&) {
    return "cannot configure detector '" + detector + "': this scene has no detectors";
  }

  // What an object perceived beyond its frames, by key (a DoorFrame's "kind": "push"), into value.
  // Returns "" or why there is none (no such object, no such property, not perceived yet).
  virtual std::string objectProperty(const std::string& name, const std::string& key, std::string& value) const {
    (void)value;
    return "scene object '" + name + "' has no property '" + key + "': this scene keeps no object properties";
  }

  // The latest camera cloud's points inside the query's shape. Returns "" or why it cannot count
  // (no perception, no cloud yet, a stale one, an unknown frame); a scene without a camera says so.
  virtual std::string countPointsInShape(const ShapeQuery&, double, ShapeQueryResult&) const {
    return "cannot count points in a shape: this scene has no camera";
  }
  // The occupancy map's occupied voxels inside the query's shape (a doorway, a footstep's swing).
  // Returns "" or why it cannot tell (no map, no cloud yet, a stale one, an unknown frame).
  virtual std::string countOccupiedInShape(const ShapeQuery&, double, OccupancyQueryResult&) const {
    return "cannot check occupancy: this scene has no occupancy map";
  }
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
  std::string configureDetections(const std::string&) override {
    return std::string("cannot configure detections") + kNoPerception;
  }
  std::string configureDetector(const std::string& detector, const std::string&) override {
    return "cannot configure detector '" + detector + "'" + kNoPerception;
  }
  std::string countPointsInShape(const ShapeQuery&, double, ShapeQueryResult&) const override {
    return std::string("cannot count points in a shape") + kNoPerception;
  }
  std::string countOccupiedInShape(const ShapeQuery&, double, OccupancyQueryResult&) const override {
    return std::string("cannot check occupancy") + kNoPerception;
  }

 private:
  static constexpr const char* kNoPerception = " (this process runs no perception)";
};

}  // namespace behavior_core
