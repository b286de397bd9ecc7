#pragma once
// The behavior scene: the persistent detections and the privileged scene objects behaviors
// reference by name (paper, "Behavior scene"). Perception feeds it detections from its own thread;
// the tick thread runs scene actions and asks whether an object is ready. One mutex guards it and
// is held only for bookkeeping (matching centroids, recomputing a few frames), never for image or
// cloud processing, so a tick does not wait on perception. No ROS headers: the ROS provider
// (ros_scene_provider) publishes frames() on tf2.

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <behavior_core/behavior_scene.h>

#include "scene_objects_plugins/object_type_registry.h"
#include "scene_objects_plugins/occupancy_map.h"
#include "scene_objects_plugins/persistent_detections.h"
#include "scene_objects_plugins/scene_object.h"

namespace scene_objects_plugins {

// "scene/<object>" for part "", else "scene/<object>/<part>".
std::string sceneFrameId(const std::string& object, const std::string& part = "");

class Scene : public behavior_core::BehaviorScene {
 public:
  // Frames that are no scene object (tf2's, e.g. "pelvis"), in world: "" or the reason.
  using FrameLookup = std::function<std::string(const std::string& frame, Eigen::Isometry3d& pose_in_world)>;

  // types must outlive the scene.
  explicit Scene(const SceneObjectTypeRegistry& types, PersistentDetectionParams params = {});
  ~Scene() override;
  void setFrameLookup(FrameLookup lookup);

  // Perception: one image's detections (centroids in world) seen from camera_in_world (its
  // optical frame) at stamp; then lost detections are pruned and live objects refreshed at now.
  void addDetections(double stamp, const std::vector<RawDetection>& detections,
                     const Eigen::Isometry3d& camera_in_world, double now);
  // Perception: the cloud of the latest image in world, for the objects that read points. Call it
  // before that image's addDetections, which refreshes the objects.
  void setCloud(std::shared_ptr<const ImageCloud> cloud);
  // The occupancy map setCloud inserts each cloud into (nullptr: none, the default).
  void setOccupancyMap(std::shared_ptr<OccupancyMap> map);
  std::shared_ptr<const OccupancyMap> occupancyMap() const;
  // Prunes and refreshes live objects without new detections (composites of robot frames move).
  void refresh(double now);

  struct Frame {
    std::string object;
    std::string part;
    Eigen::Isometry3d pose_in_world;
    double stamp;  // of the perception it comes from
    bool frozen;
  };
  // Every object's frames, objects in setup order.
  std::vector<Frame> frames() const;
  struct Detection {
    PersistentDetection detection;
    bool stable;
  };
  std::vector<Detection> persistentDetections(double now) const;
  PersistentDetectionParams detectionParams() const;
  // The detectors feeding the scene, by name (their topics), and what operators set for each.
  struct DetectorSettings {
    bool enabled = true;
    double min_confidence = 0.0;
  };
  void declareDetector(const std::string& name);
  // Settings of a declared detector (defaults for another name).
  DetectorSettings detectorSettings(const std::string& name) const;
  struct ObjectStatus {
    std::string name, type;
    bool frozen = false;
    bool ready = false;
    std::string reason;   // why it is not ready ("" when ready)
    std::string summary;  // what perception found beyond the frames (SceneObject::summary)
    double stamp = 0.0;   // of the perception its frames come from (0: none yet)
  };
  // Every object in setup order, ready as objectReady() says: for operators' views.
  std::vector<ObjectStatus> objectStatuses(double now) const;
  // The objects' definitions: a JSON array of {"type", "name", fields...}.
  std::string objectDefinitions() const;

  // behavior_core::BehaviorScene
  std::vector<std::string> objectNames() const override;
  bool objectReady(const std::string& name, double now, std::string& reason) const override;
  std::string objectProperty(const std::string& name, const std::string& key, std::string& value) const override;
  std::string setupObject(const std::string& type, const std::string& name, const std::string& fields_json,
                          double now) override;
  std::string setObjectFrozen(const std::string& name, bool frozen, double now) override;
  std::string deleteObject(const std::string& name) override;
  std::string clearObjects() override;
  std::string configureDetections(const std::string& params_json) override;  // scene_configuration.cpp
  std::string configureDetector(const std::string& detector, const std::string& settings_json) override;
  // The latest image cloud's points in the query's shape (scene_shape_queries.cpp).
  std::string countPointsInShape(const behavior_core::ShapeQuery& query, double now,
                                 behavior_core::ShapeQueryResult& result) const override;
  // The occupancy map's occupied voxels in the query's shape (scene_shape_queries.cpp).
  std::string countOccupiedInShape(const behavior_core::ShapeQuery& query, double now,
                                   behavior_core::OccupancyQueryResult& result) const override;

 private:
  class View;
  struct Entry {
    std::unique_ptr<SceneObject> object;
    std::string refresh_error;  // why the last refresh kept the old frames
  };
  Entry* findLocked(const std::string& name);
  const Entry* findLocked(const std::string& name) const;
  std::vector<std::string> sourceObjectsLocked(const SceneObject& object) const;
  bool dependsOnLocked(const std::string& object, const std::string& on) const;
  bool readyLocked(const Entry& entry, double now, std::string& reason) const;
  void refreshLocked(double now);
  // The query's shape posed in world, its frame resolved as objects see frames.
  std::string shapeInWorldLocked(const behavior_core::ShapeQuery& query, double now, CountShape& shape) const;
  // A frame as objects see it (SceneView::lookupFrame), for the scene's own queries.
  std::string lookupFrameLocked(const std::string& frame, double now, Eigen::Isometry3d& pose) const;

  const SceneObjectTypeRegistry& types_;
  mutable std::mutex mutex_;
  PersistentDetections detections_;
  Eigen::Isometry3d camera_ = Eigen::Isometry3d::Identity();
  bool has_camera_ = false;
  std::shared_ptr<const ImageCloud> cloud_;
  std::shared_ptr<OccupancyMap> occupancy_;
  FrameLookup lookup_;
  std::vector<Entry> entries_;  // setup order
  std::map<std::string, DetectorSettings> detectors_;
  std::unique_ptr<View> view_;
};

}  // namespace scene_objects_plugins
