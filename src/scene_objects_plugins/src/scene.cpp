#include "scene_objects_plugins/scene.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <functional>
#include <set>

#include <nlohmann/json.hpp>

namespace scene_objects_plugins {

using nlohmann::ordered_json;

namespace {

constexpr const char* kScenePrefix = "scene/";

// "scene/door/hinge" or "door/hinge" -> ("door", "hinge"); explicit: it named the scene.
void splitFrame(const std::string& frame, std::string& object, std::string& part, bool& explicit_scene) {
  std::string rest = frame;
  explicit_scene = rest.rfind(kScenePrefix, 0) == 0;
  if (explicit_scene) rest = rest.substr(std::char_traits<char>::length(kScenePrefix));
  auto slash = rest.find('/');
  object = rest.substr(0, slash);
  part = slash == std::string::npos ? "" : rest.substr(slash + 1);
}

// Names become tf2 frame ids: keep them to what every tool accepts.
bool validName(const std::string& name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f s", value);
  return text;
}

}  // namespace

std::string sceneFrameId(const std::string& object, const std::string& part) {
  return kScenePrefix + object + (part.empty() ? "" : "/" + part);
}

// What objects see of the scene; used only while the scene's mutex is held.
class Scene::View : public SceneView {
 public:
  explicit View(const Scene& scene) : scene_(scene) {}
  const PersistentDetections& detections() const override { return scene_.detections_; }
  bool viewpoint(Eigen::Isometry3d& camera_in_world) const override {
    camera_in_world = scene_.camera_;
    return scene_.has_camera_;
  }
  std::string lookupFrame(const std::string& frame, double now, Eigen::Isometry3d& pose, double& stamp) const override {
    std::string object, part;
    bool explicit_scene = false;
    splitFrame(frame, object, part, explicit_scene);
    if (const Entry* entry = scene_.findLocked(object)) {
      const ObjectFrame* found = entry->object->frame(part);
      if (!entry->object->hasFrames()) return "scene object '" + object + "' has no frame yet";
      if (found == nullptr) return "scene object '" + object + "' has no part '" + part + "'";
      pose = found->pose;
      stamp = entry->object->frozen ? now : entry->object->stamp();
      return "";
    }
    if (explicit_scene) return "no scene object '" + object + "'";
    if (!scene_.lookup_) return "no scene object or frame '" + frame + "'";
    std::string error = scene_.lookup_(frame, pose);
    if (!error.empty()) return "no scene object '" + frame + "', and " + error;
    stamp = now;
    return "";
  }
  std::shared_ptr<const ImageCloud> cloud() const override { return scene_.cloud_; }

 private:
  const Scene& scene_;
};

Scene::Scene(const SceneObjectTypeRegistry& types, PersistentDetectionParams params)
    : types_(types), detections_(params), view_(std::make_unique<View>(*this)) {}

Scene::~Scene() = default;

void Scene::setFrameLookup(FrameLookup lookup) {
  std::lock_guard<std::mutex> lock(mutex_);
  lookup_ = std::move(lookup);
}

Scene::Entry* Scene::findLocked(const std::string& name) {
  for (auto& entry : entries_) {
    if (entry.object->name == name) return &entry;
  }
  return nullptr;
}

const Scene::Entry* Scene::findLocked(const std::string& name) const {
  return const_cast<Scene*>(this)->findLocked(name);
}

std::vector<std::string> Scene::sourceObjectsLocked(const SceneObject& object) const {
  std::vector<std::string> sources;
  for (const auto& frame : object.sourceFrames()) {
    std::string name, part;
    bool explicit_scene = false;
    splitFrame(frame, name, part, explicit_scene);
    if (findLocked(name) != nullptr || name == object.name) sources.push_back(name);
  }
  return sources;
}

bool Scene::dependsOnLocked(const std::string& object, const std::string& on) const {
  // Every name a frame refers to counts, also of objects not set up yet: an object may name one
  // that comes later, and that one must not then derive from it. Visited once each, so a chain
  // that loops (however it came about) ends.
  std::set<std::string> visited;
  std::vector<std::string> pending{object};
  while (!pending.empty()) {
    const std::string current = pending.back();
    pending.pop_back();
    if (current == on) return true;
    if (!visited.insert(current).second) continue;
    const Entry* entry = findLocked(current);
    if (entry == nullptr) continue;
    for (const auto& frame : entry->object->sourceFrames()) {
      std::string name, part;
      bool explicit_scene = false;
      splitFrame(frame, name, part, explicit_scene);
      if (name != current) pending.push_back(name);
    }
  }
  return false;
}

void Scene::refreshLocked(double now) {
  detections_.prune(now);
  // Sources before the objects derived from them (setup refuses cycles).
  std::set<std::string> done;
  std::function<void(Entry&)> visit = [&](Entry& entry) {
    if (!done.insert(entry.object->name).second) return;
    for (const auto& source : sourceObjectsLocked(*entry.object)) {
      if (Entry* s = findLocked(source)) visit(*s);
    }
    if (!entry.object->frozen) entry.refresh_error = entry.object->refresh(*view_, now);
  };
  for (auto& entry : entries_) visit(entry);
}

void Scene::addDetections(double stamp, const std::vector<RawDetection>& detections,
                          const Eigen::Isometry3d& camera_in_world, double now) {
  std::lock_guard<std::mutex> lock(mutex_);
  detections_.update(stamp, detections);
  if (camera_in_world.matrix().allFinite()) {
    camera_ = camera_in_world;
    has_camera_ = true;
  }
  refreshLocked(now);
}

std::string Scene::lookupFrameLocked(const std::string& frame, double now, Eigen::Isometry3d& pose) const {
  double stamp = 0.0;
  return view_->lookupFrame(frame, now, pose, stamp);
}

void Scene::setCloud(std::shared_ptr<const ImageCloud> cloud) {
  std::shared_ptr<OccupancyMap> map;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    map = occupancy_;
    cloud_ = cloud;
  }
  // The map has its own lock and casts its rays outside it: the scene's lock is not held.
  if (map && cloud) map->insert(*cloud);
}

void Scene::setOccupancyMap(std::shared_ptr<OccupancyMap> map) {
  std::lock_guard<std::mutex> lock(mutex_);
  occupancy_ = std::move(map);
}

std::shared_ptr<const OccupancyMap> Scene::occupancyMap() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return occupancy_;
}

void Scene::refresh(double now) {
  std::lock_guard<std::mutex> lock(mutex_);
  refreshLocked(now);
}

std::vector<Scene::Frame> Scene::frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Frame> frames;
  for (const auto& entry : entries_) {
    for (const auto& frame : entry.object->frames()) {
      frames.push_back({entry.object->name, frame.part, frame.pose, entry.object->stamp(), entry.object->frozen});
    }
  }
  return frames;
}

std::vector<Scene::Detection> Scene::persistentDetections(double now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Detection> result;
  for (const auto& detection : detections_.all()) result.push_back({detection, detections_.isStable(detection, now)});
  return result;
}

std::string Scene::objectDefinitions() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ordered_json array = ordered_json::array();
  for (const auto& entry : entries_) {
    ordered_json object = ordered_json::object();
    writeObjectFields(*entry.object, object);
    array.push_back(std::move(object));
  }
  return array.dump(2);
}

std::vector<std::string> Scene::objectNames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  for (const auto& entry : entries_) names.push_back(entry.object->name);
  return names;
}

bool Scene::objectReady(const std::string& name, double now, std::string& reason) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Entry* entry = findLocked(name);
  if (entry == nullptr) {
    reason = "no scene object '" + name + "'";
    return false;
  }
  return readyLocked(*entry, now, reason);
}

std::string Scene::objectProperty(const std::string& name, const std::string& key, std::string& value) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Entry* entry = findLocked(name);
  if (entry == nullptr) return "no scene object '" + name + "'";
  value = entry->object->property(key);
  if (value.empty())
    return "scene object '" + name + "' (" + entry->object->typeName() + ") has no property '" + key + "'" +
           (entry->object->hasFrames() ? "" : " yet");
  return "";
}

bool Scene::readyLocked(const Entry& entry, double now, std::string& reason) const {
  const SceneObject& object = *entry.object;
  if (!object.hasFrames()) {
    reason = "scene object '" + object.name + "' has no frame yet";
    return false;
  }
  const double age = now - object.stamp();
  if (object.frozen || age <= object.timeout) return true;
  reason =
      "scene object '" + object.name + "' is stale for " + seconds(age) + " (timeout " + seconds(object.timeout) + ")";
  if (!entry.refresh_error.empty()) reason += ": " + entry.refresh_error;
  return false;
}

std::vector<Scene::ObjectStatus> Scene::objectStatuses(double now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ObjectStatus> statuses;
  for (const auto& entry : entries_) {
    ObjectStatus status;
    status.name = entry.object->name;
    status.type = entry.object->typeName();
    status.frozen = entry.object->frozen;
    status.stamp = entry.object->hasFrames() ? entry.object->stamp() : 0.0;
    status.ready = readyLocked(entry, now, status.reason);
    status.summary = entry.object->summary();
    statuses.push_back(status);
  }
  return statuses;
}

std::string Scene::setupObject(const std::string& type, const std::string& name, const std::string& fields_json,
                               double now) {
  if (!validName(name)) return "scene object name '" + name + "' is not 1-64 letters, digits, '_' or '-'";
  auto object = types_.create(type);
  if (object == nullptr) return "unknown scene object type '" + type + "' (known: " + types_.knownTypesText() + ")";
  ordered_json fields = ordered_json::parse(fields_json.empty() ? "{}" : fields_json, nullptr, false);
  if (fields.is_discarded() || !fields.is_object()) return "the fields of '" + name + "' are not a JSON object";
  fields["name"] = name;
  auto problems = readObjectFields(*object, fields, true);
  if (!problems.empty()) {
    std::string text = "cannot set up " + type + " '" + name + "':";
    for (const auto& problem : problems) text += " " + problem + ";";
    text.pop_back();
    return text;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& source : sourceObjectsLocked(*object)) {
    if (dependsOnLocked(source, name))
      return "'" + name + "' cannot derive from '" + source + "', which derives from it";
  }
  std::string error = object->setup(*view_, now);
  if (error.empty()) error = object->refresh(*view_, now);
  if (!error.empty()) return "cannot set up " + type + " '" + name + "': " + error;
  if (Entry* existing = findLocked(name)) {
    existing->object = std::move(object);
    existing->refresh_error.clear();
  } else {
    entries_.push_back({std::move(object), ""});
  }
  return "";
}

std::string Scene::setObjectFrozen(const std::string& name, bool frozen, double now) {
  std::lock_guard<std::mutex> lock(mutex_);
  Entry* entry = findLocked(name);
  if (entry == nullptr) return "no scene object '" + name + "'";
  entry->object->frozen = frozen;
  if (!frozen) entry->refresh_error = entry->object->refresh(*view_, now);
  return "";
}

std::string Scene::deleteObject(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (findLocked(name) == nullptr) return "no scene object '" + name + "'";
  for (const auto& entry : entries_) {
    if (entry.object->name != name && dependsOnLocked(entry.object->name, name)) {
      return "'" + name + "' is a source of '" + entry.object->name + "': delete that first";
    }
  }
  entries_.erase(
      std::remove_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.object->name == name; }),
      entries_.end());
  return "";
}

std::string Scene::clearObjects() {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
  return "";
}

}  // namespace scene_objects_plugins
