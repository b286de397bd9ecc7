#pragma once
// Scene object types: the pluginlib base class (SceneObjectType) and the object it creates. An
// object declares its fields with behavior_core's FieldSet, the machinery node definitions use, so
// one declaration gives its JSON I/O, checks, and mirroring rules; the scene (scene.h) owns the
// objects, gives them what they derive from (SceneView) and publishes their frames.
//
// Every frame is a pose in the world frame. An object's stamp is the time of the perception its
// frames come from (not when they were computed), so the scene can tell a stale frame from a fresh
// one. No ROS headers.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

#include <behavior_core/field.h>

#include "scene_objects_plugins/persistent_detections.h"
#include "scene_objects_plugins/image_cloud.h"

namespace scene_objects_plugins {

// One frame of an object: part "" is scene/<name>, any other scene/<name>/<part>.
struct ObjectFrame {
  std::string part;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in world
};

// What an object may read of the scene when it sets up or refreshes.
class SceneView {
 public:
  virtual ~SceneView() = default;
  virtual const PersistentDetections& detections() const = 0;
  // The camera's optical frame (z forward, x right) in world at the latest detections; false
  // before any.
  virtual bool viewpoint(Eigen::Isometry3d& camera_in_world) const = 0;
  // A frame by name: a scene object ("ball", "scene/ball", "door/hinge"), else any other frame the
  // process knows (tf2: "pelvis"). stamp: when it was perceived (now for frozen objects and tf2
  // frames). Returns "" or the reason.
  virtual std::string lookupFrame(const std::string& frame, double now, Eigen::Isometry3d& pose,
                                  double& stamp) const = 0;
  // The latest point cloud in world (objects that work on points alone: a table's edge); null
  // before any.
  virtual std::shared_ptr<const ImageCloud> cloud() const = 0;
};

class SceneObject {
 public:
  SceneObject();
  virtual ~SceneObject() = default;
  SceneObject(const SceneObject&) = delete;
  SceneObject& operator=(const SceneObject&) = delete;

  const std::string& typeName() const { return type_name_; }
  void setTypeName(std::string type_name) { type_name_ = std::move(type_name); }
  behavior_core::FieldSet& fields() { return fields_; }
  const behavior_core::FieldSet& fields() const { return fields_; }

  // Declared fields every object has.
  std::string name;
  double timeout = 1.0;  // s: older perception makes the object stale
  bool frozen = false;   // frames kept as they are, never stale

  // After its fields are read: chooses what the object follows (a detection, its sources).
  // Returns "" or why it cannot be set up now ("no stable sports_ball detection").
  virtual std::string setup(const SceneView& view, double now) = 0;
  // Recomputes the frames from current perception (never called while frozen). Returns "" or why
  // the frames could not be refreshed; they are then kept, with their old stamp.
  virtual std::string refresh(const SceneView& view, double now) = 0;
  // The scene objects this one derives from, by object name (not frame name), so the scene
  // refreshes them first and refuses to delete them under it. Frame names that are no scene
  // object are left out by the scene.
  virtual std::vector<std::string> sourceFrames() const { return {}; }
  // What perception found beyond the frames, for operators ("push door, hinge on the right,
  // closed"); empty when there is nothing to say.
  virtual std::string summary() const { return {}; }
  // One perceived property by key, what node types route on (a DoorFrame's "kind"); "" when the
  // object has none by that key or has not perceived it yet.
  virtual std::string property(const std::string& /*key*/) const { return {}; }

  const std::vector<ObjectFrame>& frames() const { return frames_; }
  bool hasFrames() const { return !frames_.empty(); }
  double stamp() const { return stamp_; }
  // The frame named part ("" for the object's own), or null.
  const ObjectFrame* frame(const std::string& part) const;

 protected:
  void setFrames(std::vector<ObjectFrame> frames, double stamp) {
    frames_ = std::move(frames);
    stamp_ = stamp;
  }

 private:
  std::string type_name_;
  behavior_core::FieldSet fields_;
  std::vector<ObjectFrame> frames_;
  double stamp_ = 0.0;
};

// Adds "type", then every declared field (rounded for files).
void writeObjectFields(const SceneObject& object, nlohmann::ordered_json& out);
// Reads the declared fields present in in (an object); "type" is skipped; unknown keys and missing
// required fields (when require_all) are problems. Fields with problems keep their value.
std::vector<std::string> readObjectFields(SceneObject& object, const nlohmann::ordered_json& in, bool require_all);

// The pluginlib base class: one per object type, a factory of its objects.
class SceneObjectType {
 public:
  virtual ~SceneObjectType() = default;
  virtual std::unique_ptr<SceneObject> create() const = 0;
};

template <class ObjectT>
class SceneObjectTypeOf : public SceneObjectType {
 public:
  std::unique_ptr<SceneObject> create() const override { return std::make_unique<ObjectT>(); }
};

}  // namespace scene_objects_plugins
