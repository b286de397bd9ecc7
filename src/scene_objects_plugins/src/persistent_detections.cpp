#include "scene_objects_plugins/persistent_detections.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace scene_objects_plugins {

double PersistentDetection::frequency(double now, double window) const {
  if (window <= 0.0) return 0.0;
  auto count = std::count_if(history.begin(), history.end(), [&](const Sample& s) { return s.stamp > now - window; });
  return static_cast<double>(count) / window;
}

double PersistentDetection::meanConfidence(double now, double window) const {
  double sum = 0.0;
  int count = 0;
  for (const auto& sample : history) {
    if (sample.stamp <= now - window) continue;
    sum += sample.confidence;
    ++count;
  }
  return count == 0 ? 0.0 : sum / count;
}

PersistentDetections::PersistentDetections(PersistentDetectionParams params) : params_(params) {}

void PersistentDetections::update(double stamp, const std::vector<RawDetection>& batch) {
  if (!std::isfinite(stamp)) return;
  std::vector<const RawDetection*> raws;
  for (const auto& raw : batch) {
    if (raw.position.allFinite() && std::isfinite(raw.confidence)) raws.push_back(&raw);
  }
  // Every admissible (distance, raw, track) pair, closest first: a greedy assignment, which for the
  // few objects of one class in view gives the same result as an optimal one.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t r = 0; r < raws.size(); ++r) {
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
      if (tracks_[t].class_name != raws[r]->class_name) continue;
      double distance = (tracks_[t].position - raws[r]->position).norm();
      if (distance <= params_.match_distance) pairs.emplace_back(distance, r, t);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> raw_used(raws.size(), false), track_used(tracks_.size(), false);
  const double alpha = std::clamp(params_.position_alpha, 0.0, 1.0);
  auto add_sample = [&](PersistentDetection& track, double confidence) {
    PersistentDetection::Sample sample{stamp, std::clamp(confidence, 0.0, 1.0)};
    // Batches from several detectors may arrive out of order: keep the history sorted.
    auto at = std::upper_bound(track.history.begin(), track.history.end(), stamp,
                               [](double t, const PersistentDetection::Sample& s) { return t < s.stamp; });
    track.history.insert(at, sample);
    track.last_seen = std::max(track.last_seen, stamp);
    while (!track.history.empty() && track.history.front().stamp <= track.last_seen - params_.history_window) {
      track.history.pop_front();
    }
  };
  for (const auto& [distance, r, t] : pairs) {
    if (raw_used[r] || track_used[t]) continue;
    raw_used[r] = track_used[t] = true;
    auto& track = tracks_[t];
    track.position = alpha * raws[r]->position + (1.0 - alpha) * track.position;
    if (raws[r]->points) track.points = raws[r]->points;
    add_sample(track, raws[r]->confidence);
  }
  for (std::size_t r = 0; r < raws.size(); ++r) {
    if (raw_used[r]) continue;
    PersistentDetection track;
    track.id = next_id_++;
    track.class_name = raws[r]->class_name;
    track.position = raws[r]->position;
    track.points = raws[r]->points;
    track.first_seen = track.last_seen = stamp;
    add_sample(track, raws[r]->confidence);
    tracks_.push_back(std::move(track));
  }
}

void PersistentDetections::prune(double now) {
  tracks_.erase(
      std::remove_if(tracks_.begin(), tracks_.end(),
                     [&](const PersistentDetection& track) { return track.last_seen <= now - params_.history_window; }),
      tracks_.end());
}

bool PersistentDetections::isStable(const PersistentDetection& detection, double now) const {
  return detection.frequency(now, params_.history_window) >= params_.stable_frequency &&
         detection.meanConfidence(now, params_.history_window) >= params_.stable_confidence;
}

std::vector<const PersistentDetection*> PersistentDetections::stable(double now, const std::string& class_name) const {
  std::vector<const PersistentDetection*> result;
  for (const auto& track : tracks_) {
    if ((class_name.empty() || track.class_name == class_name) && isStable(track, now)) result.push_back(&track);
  }
  return result;
}

const PersistentDetection* PersistentDetections::find(std::uint64_t id) const {
  for (const auto& track : tracks_) {
    if (track.id == id) return &track;
  }
  return nullptr;
}

}  // namespace scene_objects_plugins
