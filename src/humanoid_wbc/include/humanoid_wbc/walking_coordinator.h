#pragma once
// The footstep plans the controller runs: it hands them to the locomotion (walking generator),
// aims the feet (SwingAim), turns the generator's events into the plans' statuses with their
// expected completion, and sequences the corrective steps after each plan (StanceCorrection).
// Pure logic, no ROS: the controller gives it the measured soles and CoM every tick.

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "humanoid_wbc/controller_parameters.h"
#include "humanoid_wbc/part_command.h"
#include "humanoid_wbc/stance_correction.h"
#include "humanoid_wbc/swing_aim.h"
#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

class Locomotion;

class WalkingCoordinator {
 public:
  explicit WalkingCoordinator(const ControllerParameters& parameters);
  ~WalkingCoordinator();

  bool walking() const;
  bool plansRunning() const { return !pending_plans_.empty(); }  // accepted, not yet reported done
  SwingAim& feet() { return feet_; }
  const SwingAim& feet() const { return feet_; }

  // The walking generator stands on these soles with the CoM from `com`, dropping any plan (its
  // callers report those, or none ran); the feet drop their offsets.
  void standOn(const std::array<Eigen::Isometry3d, 2>& soles, const Eigen::Vector3d& com);
  // A plan the controller accepts to walk: QUEUED with its expected completion, or FAILED with
  // the generator's reason.
  CommandStatusUpdate submit(double now, const std::string& command_id, const std::vector<PlannedFootstep>& steps,
                             bool override_queue);
  // Stops the walk when `id` names a running plan (or is empty: all).
  void stop(const std::string& id, const std::string& reason);
  // After a fall: every running plan FAILED with the reason, corrections dropped.
  void failAll(const std::string& reason, std::vector<CommandStatusUpdate>* updates);

  // One tick, first part: the walking reference (balance-corrected when balance is on) and the
  // feet's aim from the measured soles (world, flattened).
  const WalkingReference& track(double now, const Eigen::Vector3d& measured_com,
                                const Eigen::Vector3d& measured_com_velocity,
                                const std::array<Eigen::Isometry3d, 2>& measured_soles);
  // One tick, second part: the generator's events as statuses; a plan that ends starts its
  // corrective steps from the measured soles and CoM (reported EXECUTING with the new expected
  // completion), and completes once they are done.
  void report(double now, const std::array<Eigen::Isometry3d, 2>& measured_soles, const Eigen::Vector3d& measured_com,
              std::vector<CommandStatusUpdate>* updates);

  // s one corrective step takes at most: the weight back between the feet, the step's transfer
  // and swing at the default timing, the weight back again.
  double correctionStepTime() const;

 private:
  // At the end of plan `command_id`: true when a corrective step now follows.
  bool correctStance(const std::string& command_id, const std::array<Eigen::Isometry3d, 2>& soles,
                     const Eigen::Vector3d& com);
  // now + the generator's time left for the plan + `corrections` corrective steps; 0 when unknown.
  double expectedCompletion(double now, const std::string& command_id, int corrections) const;
  void forget(const std::string& command_id);

  const ControllerParameters& parameters_;
  std::unique_ptr<Locomotion> locomotion_;
  SwingAim feet_;
  StanceCorrection stance_correction_;
  std::vector<std::string> pending_plans_;  // footstep plans not yet reported done
  // The last sole pose per side of each pending plan (world), for the correction and its report.
  std::map<std::string, std::array<std::optional<Eigen::Isometry3d>, 2>> plan_final_soles_;
};

}  // namespace humanoid_wbc
