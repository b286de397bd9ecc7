#pragma once
// What the controller's feet and center of mass follow: the walking pattern generator with the
// balance stabilizer on the measured CoM, or (in a build without the generator) a standing
// reference that refuses footsteps. One implementation is linked, chosen by CMake.

#include <memory>
#include <string>
#include <vector>

#include "humanoid_wbc/controller_parameters.h"
#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

class Locomotion {
 public:
  static std::unique_ptr<Locomotion> create(const ControllerParameters& parameters);
  virtual ~Locomotion() = default;

  virtual void reset(const Eigen::Isometry3d& left_sole, const Eigen::Isometry3d& right_sole,
                     const Eigen::Vector3d& com) = 0;
  // Empty, or why the plan is refused.
  virtual std::string addFootsteps(const std::vector<PlannedFootstep>& steps, bool override_queue) = 0;
  virtual void stop(const std::string& reason) = 0;
  virtual bool isWalking() const = 0;
  // One control tick; com_position of the result is corrected by the stabilizer when balance is on.
  virtual const WalkingReference& update(const Eigen::Vector3d& measured_com,
                                         const Eigen::Vector3d& measured_com_velocity, bool balance) = 0;
  virtual std::vector<FootstepEvent> takeEvents() = 0;
  // s from now until plan `command_id` completes as queued now; -1 when it cannot tell.
  virtual double plannedTimeLeft(const std::string& command_id) const = 0;
};

}  // namespace humanoid_wbc
