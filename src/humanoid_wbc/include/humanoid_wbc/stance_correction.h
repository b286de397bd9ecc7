#pragma once
// Corrective steps after a footstep plan. Each step lands where the legs put the foot relative
// to the stance foot, and the servos' tracking error (the stance hip roll sags under the load,
// long steps land short) sums over a plan: 2 m of 0.2 m steps end up to 14 cm off. Once the
// plan's last step is down and the weight is back between the feet, the foot furthest from its
// planned pose steps to it, then the other, until both are within tolerance or the steps allowed
// are spent. A step from standing is short and lands within about 2 cm; a foot's next correction
// aims past the target by what its previous one missed by, since that miss barely depends on the
// aim. Pure logic, no ROS: the controller measures the soles and walks the steps.

#include <algorithm>
#include <array>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

struct StanceCorrectionParameters {
  int max_steps = 0;                 // per plan; 0: off
  double position_tolerance = 0.01;  // m
  double yaw_tolerance_deg = 1.5;
  double max_aim_offset = 0.03;  // m: the most a correction aims past its target
  double max_aim_offset_yaw_deg = 3.0;
};

// How far a measured sole is from its target, on the floor.
struct SoleError {
  double position = 0.0;  // m
  double yaw_deg = 0.0;   // absolute
};
SoleError soleError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& measured);
// The larger error of the two feet against their targets (sides without a target count 0).
SoleError worstSoleError(const std::array<std::optional<Eigen::Isometry3d>, 2>& targets,
                         const std::array<Eigen::Isometry3d, 2>& measured);

class StanceCorrection {
 public:
  explicit StanceCorrection(const StanceCorrectionParameters& parameters) : parameters_(parameters) {}

  // A plan ended; `targets` are its last sole pose per side (world), empty for a side it did not
  // move. Replaces any correction in progress.
  void start(const std::string& command_id, const std::array<std::optional<Eigen::Isometry3d>, 2>& targets);
  void cancel() { command_id_.clear(); }
  bool active() const { return !command_id_.empty(); }
  const std::string& commandId() const { return command_id_; }
  // Corrective steps still allowed to the correction in progress.
  int stepsLeft() const { return active() ? std::max(0, parameters_.max_steps - steps_taken_) : 0; }

  // With the feet standing where `measured` (world, flattened) has them: the next corrective
  // step (of the foot furthest out, other than `skip_side`), or none when the feet are within
  // tolerance or no steps are left. accept() the step once it is walked; the correction ends with
  // cancel().
  std::optional<PlannedFootstep> next(const std::array<Eigen::Isometry3d, 2>& measured, int skip_side = -1) const;
  void accept(const PlannedFootstep& step);

 private:
  bool withinTolerance(const SoleError& error) const;

  StanceCorrectionParameters parameters_;
  std::string command_id_;
  std::array<std::optional<Eigen::Isometry3d>, 2> targets_;
  std::array<Eigen::Isometry3d, 2> aims_;  // of each side's last correction step
  std::array<bool, 2> stepped_ = {false, false};
  int steps_taken_ = 0;
};

}  // namespace humanoid_wbc
