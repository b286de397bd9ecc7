#include "humanoid_wbc/walking_coordinator.h"

#include <algorithm>

#include "humanoid_wbc/locomotion.h"

namespace humanoid_wbc {

WalkingCoordinator::WalkingCoordinator(const ControllerParameters& parameters)
    : parameters_(parameters),
      locomotion_(Locomotion::create(parameters)),
      feet_(parameters.aim_from_measured_stance, parameters.aim_blend_time),
      stance_correction_(parameters.stance_correction) {}

WalkingCoordinator::~WalkingCoordinator() = default;

bool WalkingCoordinator::walking() const { return locomotion_->isWalking(); }

void WalkingCoordinator::standOn(const std::array<Eigen::Isometry3d, 2>& soles, const Eigen::Vector3d& com) {
  feet_.clearOffsets();
  locomotion_->reset(soles[0], soles[1], com);
  locomotion_->takeEvents();
}

double WalkingCoordinator::correctionStepTime() const {
  const WalkingParameters& w = parameters_.walking;
  return w.final_transfer_duration + std::max(w.default_transfer_duration, w.initial_transfer_duration) +
         w.default_swing_duration + w.final_transfer_duration;
}

double WalkingCoordinator::expectedCompletion(double now, const std::string& command_id, int corrections) const {
  const double left = locomotion_->plannedTimeLeft(command_id);
  if (left < 0) return 0.0;
  return now + left + corrections * correctionStepTime();
}

CommandStatusUpdate WalkingCoordinator::submit(double now, const std::string& command_id,
                                               const std::vector<PlannedFootstep>& steps, bool override_queue) {
  CommandStatusUpdate update;
  update.command_id = command_id;
  update.state = CommandState::Failed;
  std::vector<PlannedFootstep> planned = steps;
  for (PlannedFootstep& step : planned) step.command_id = command_id;
  update.reason = locomotion_->addFootsteps(planned, override_queue);
  if (!update.reason.empty()) {
    update.reason = "footstep plan '" + command_id + "': " + update.reason;
    return update;
  }
  update.state = CommandState::Queued;
  update.expected_completion = expectedCompletion(now, command_id, parameters_.stance_correction.max_steps);
  pending_plans_.push_back(command_id);
  auto& final_soles = plan_final_soles_[command_id];
  for (const PlannedFootstep& step : planned) final_soles[static_cast<int>(step.side)] = step.sole_pose;
  return update;
}

void WalkingCoordinator::stop(const std::string& id, const std::string& reason) {
  const bool plan_named =
      id.empty() || std::find(pending_plans_.begin(), pending_plans_.end(), id) != pending_plans_.end();
  if (plan_named && locomotion_->isWalking()) locomotion_->stop(reason);
}

void WalkingCoordinator::failAll(const std::string& reason, std::vector<CommandStatusUpdate>* updates) {
  for (const std::string& id : pending_plans_) {
    CommandStatusUpdate update;
    update.command_id = id;
    update.state = CommandState::Failed;
    update.reason = "footstep plan '" + id + "': " + reason;
    updates->push_back(update);
  }
  pending_plans_.clear();
  plan_final_soles_.clear();
  stance_correction_.cancel();
}

const WalkingReference& WalkingCoordinator::track(double now, const Eigen::Vector3d& measured_com,
                                                  const Eigen::Vector3d& measured_com_velocity,
                                                  const std::array<Eigen::Isometry3d, 2>& measured_soles) {
  const WalkingReference& reference =
      locomotion_->update(measured_com, measured_com_velocity, parameters_.balance_enabled);
  feet_.update(now, reference, measured_soles);
  return reference;
}

void WalkingCoordinator::forget(const std::string& command_id) {
  pending_plans_.erase(std::remove(pending_plans_.begin(), pending_plans_.end(), command_id), pending_plans_.end());
  plan_final_soles_.erase(command_id);
}

void WalkingCoordinator::report(double now, const std::array<Eigen::Isometry3d, 2>& measured_soles,
                                const Eigen::Vector3d& measured_com, std::vector<CommandStatusUpdate>* updates) {
  for (const FootstepEvent& event : locomotion_->takeEvents()) {
    CommandStatusUpdate update;
    update.command_id = event.command_id;
    const bool correcting = stance_correction_.active() && stance_correction_.commandId() == event.command_id;
    if (event.kind == FootstepEvent::Kind::StepStarted && event.step_index == 0 && !correcting) {
      update.state = CommandState::Executing;
      update.expected_completion = expectedCompletion(now, event.command_id, parameters_.stance_correction.max_steps);
    } else if (event.kind == FootstepEvent::Kind::PlanCompleted) {
      if (correctStance(event.command_id, measured_soles, measured_com)) {
        // Still executing: this corrective step, then at most the ones left.
        update.state = CommandState::Executing;
        update.expected_completion = expectedCompletion(now, event.command_id, stance_correction_.stepsLeft());
        updates->push_back(update);
        continue;
      }
      update.state = CommandState::Completed;
      auto final_soles = plan_final_soles_.find(event.command_id);
      if (final_soles != plan_final_soles_.end()) {
        const SoleError error = worstSoleError(final_soles->second, measured_soles);
        update.position_error = error.position;
        update.orientation_error_deg = error.yaw_deg;
      }
    } else if (event.kind == FootstepEvent::Kind::PlanAborted) {
      update.state = CommandState::Aborted;
      update.reason = event.reason;
      if (correcting) stance_correction_.cancel();
    } else {
      continue;
    }
    if (update.state != CommandState::Executing) forget(event.command_id);
    updates->push_back(update);
  }
}

bool WalkingCoordinator::correctStance(const std::string& command_id, const std::array<Eigen::Isometry3d, 2>& soles,
                                       const Eigen::Vector3d& com) {
  const bool correcting = stance_correction_.active() && stance_correction_.commandId() == command_id;
  if (locomotion_->isWalking()) {
    // Another plan's steps follow at once: they decide where the feet go.
    if (correcting) stance_correction_.cancel();
    return false;
  }
  if (!correcting) {
    auto final_soles = plan_final_soles_.find(command_id);
    if (final_soles == plan_final_soles_.end()) return false;
    stance_correction_.start(command_id, final_soles->second);
  }
  std::optional<PlannedFootstep> step = stance_correction_.next(soles);
  if (step) standOn(soles, com);  // from where the feet really are, as a plan sent while standing
  for (int attempt = 0; step && attempt < 2; ++attempt) {
    if (locomotion_->addFootsteps({*step}, false).empty()) {
      stance_correction_.accept(*step);
      return true;
    }
    // Out of one step's limits from where the other foot stands (a foot that drifted inward
    // would step too close to it): the other foot first.
    step = attempt == 0 ? stance_correction_.next(soles, static_cast<int>(step->side)) : std::nullopt;
  }
  stance_correction_.cancel();  // done, or nothing feasible: the plan ends where it is
  return false;
}

}  // namespace humanoid_wbc
