#pragma once
// Persistent detections: raw detections (class, confidence, 3D centroid in the world) matched over
// time into tracks with stable ids, as the paper's behavior scene keeps them. A track is matched by
// class within a distance gate, its position low-pass filtered, and it is stable while its
// detection frequency over the history window (which decays once it is no longer seen) and its mean
// confidence stay above thresholds. Tracks with no detection inside the window are pruned.
// No ROS: stamps are seconds on the caller's clock.

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace scene_objects_plugins {

struct PersistentDetectionParams {
  double match_distance = 0.5;      // m: a raw detection farther than this from a track starts a new one
  double history_window = 2.0;      // s of detections kept per track; a track not seen for this long is lost
  double position_alpha = 0.5;      // weight of a new centroid in the filtered position (1 = no filtering)
  double stable_frequency = 1.0;    // Hz over the history window, at least, to be stable
  double stable_confidence = 0.25;  // mean confidence over the history window, at least, to be stable
};

// The depth points under one detection's mask, in the world frame.
using MaskPointsInWorld = std::shared_ptr<const std::vector<Eigen::Vector3f>>;

// One detection in one image, its centroid already in the world frame.
struct RawDetection {
  std::string class_name;
  double confidence = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  MaskPointsInWorld points;  // optional: for objects fitted to points (a door's panel plane)
};

struct PersistentDetection {
  std::uint64_t id = 0;  // unique for the tracker's lifetime, never reused
  std::string class_name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // filtered, world
  MaskPointsInWorld points;                            // of its latest detection that had them
  double first_seen = 0.0;
  double last_seen = 0.0;
  struct Sample {
    double stamp;
    double confidence;
  };
  std::deque<Sample> history;  // oldest first, all inside the window ending at the latest update

  // Detections per second over the window ending at now: it decays as samples leave the window.
  double frequency(double now, double window) const;
  // Mean confidence of the samples inside the window ending at now (0 when none).
  double meanConfidence(double now, double window) const;
};

class PersistentDetections {
 public:
  explicit PersistentDetections(PersistentDetectionParams params = {});

  const PersistentDetectionParams& params() const { return params_; }
  void setParams(const PersistentDetectionParams& params) { params_ = params; }
  // One image's detections, taken at stamp. Each raw detection goes to the nearest unmatched
  // track of its class within the gate (closest pairs first), or starts a new track. Raw
  // detections with a non-finite centroid or confidence are ignored.
  void update(double stamp, const std::vector<RawDetection>& batch);
  // Drops tracks with no detection inside the window ending at now.
  void prune(double now);

  bool isStable(const PersistentDetection& detection, double now) const;
  // Every track, by id (creation order).
  const std::vector<PersistentDetection>& all() const { return tracks_; }
  // The stable tracks at now, of class_name (any when empty), by id.
  std::vector<const PersistentDetection*> stable(double now, const std::string& class_name = "") const;
  const PersistentDetection* find(std::uint64_t id) const;
  void clear() { tracks_.clear(); }

 private:
  PersistentDetectionParams params_;
  std::vector<PersistentDetection> tracks_;
  std::uint64_t next_id_ = 1;
};

}  // namespace scene_objects_plugins
