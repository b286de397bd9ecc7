// What operators and scene actions configure in the scene besides its objects: the persistent
// detections' parameters and each detector's settings. Each change is checked whole before any of
// it applies: a bad key or value is refused with its name, and nothing changes.
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene_objects_plugins/scene.h"

namespace scene_objects_plugins {

namespace {

using nlohmann::json;

// The JSON object in text, or why it is none.
std::string parseObject(const std::string& text, json& object) {
  object = json::parse(text.empty() ? "{}" : text, nullptr, false);
  if (object.is_discarded()) return "not JSON: " + text;
  if (!object.is_object()) return "not a JSON object: " + text;
  return "";
}

std::string number(const json& object, const char* key, double low, double high, double& value) {
  if (!object.contains(key)) return "";
  const json& v = object.at(key);
  if (!v.is_number()) return std::string(key) + " is not a number";
  const double x = v.get<double>();
  if (!(x >= low && x <= high)) {
    std::ostringstream text;
    text << key << " " << x << " is outside " << low << " .. " << high;
    return text.str();
  }
  value = x;
  return "";
}

std::string unknownKey(const json& object, std::initializer_list<const char*> known) {
  for (const auto& item : object.items()) {
    bool found = false;
    for (const char* key : known) found = found || item.key() == key;
    if (found) continue;
    std::string list;
    for (const char* key : known) list += (list.empty() ? "" : ", ") + std::string(key);
    return "unknown setting '" + item.key() + "' (known: " + list + ")";
  }
  return "";
}

}  // namespace

PersistentDetectionParams Scene::detectionParams() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return detections_.params();
}

std::string Scene::configureDetections(const std::string& params_json) {
  json object;
  std::string error = parseObject(params_json, object);
  if (!error.empty()) return "detection parameters: " + error;
  error = unknownKey(object,
                     {"match_distance", "history_window", "position_alpha", "stable_frequency", "stable_confidence"});
  std::lock_guard<std::mutex> lock(mutex_);
  PersistentDetectionParams params = detections_.params();
  for (const std::string& problem : {error, number(object, "match_distance", 0.01, 10.0, params.match_distance),
                                     number(object, "history_window", 0.1, 60.0, params.history_window),
                                     number(object, "position_alpha", 0.01, 1.0, params.position_alpha),
                                     number(object, "stable_frequency", 0.0, 100.0, params.stable_frequency),
                                     number(object, "stable_confidence", 0.0, 1.0, params.stable_confidence)}) {
    if (!problem.empty()) return "detection parameters: " + problem;
  }
  detections_.setParams(params);
  return "";
}

void Scene::declareDetector(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  detectors_.emplace(name, DetectorSettings{});
}

Scene::DetectorSettings Scene::detectorSettings(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = detectors_.find(name);
  return found == detectors_.end() ? DetectorSettings{} : found->second;
}

std::string Scene::configureDetector(const std::string& detector, const std::string& settings_json) {
  json object;
  std::string error = parseObject(settings_json, object);
  if (!error.empty()) return "detector '" + detector + "': " + error;
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = detectors_.find(detector);
  if (found == detectors_.end()) {
    std::string known;
    for (const auto& entry : detectors_) known += (known.empty() ? "" : ", ") + entry.first;
    return "no detector '" + detector + "' (known: " + (known.empty() ? "none" : known) + ")";
  }
  DetectorSettings settings = found->second;
  error = unknownKey(object, {"enabled", "min_confidence"});
  if (error.empty() && object.contains("enabled")) {
    if (object.at("enabled").is_boolean())
      settings.enabled = object.at("enabled").get<bool>();
    else
      error = "enabled is not true or false";
  }
  if (error.empty()) error = number(object, "min_confidence", 0.0, 1.0, settings.min_confidence);
  if (!error.empty()) return "detector '" + detector + "': " + error;
  found->second = settings;
  return "";
}

}  // namespace scene_objects_plugins
