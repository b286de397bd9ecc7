#include "humanoid_wbc/part_executor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace humanoid_wbc {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string formatError(const char* what, double value, double tolerance, const char* unit) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), "%s error %.3f %s exceeds tolerance %.3f %s", what, value, unit, tolerance,
                unit);
  return buffer;
}

}  // namespace

PartExecutor::PartExecutor(BodyPart part, const RobotModel& model, const ControllerParameters& parameters)
    : part_(part), info_(bodyPartInfo(part)), parameters_(parameters) {
  for (const std::string& joint : info_.joints) joints_.push_back(model.jointIndex(joint));
  if (!info_.control_frame.empty()) control_link_ = model.linkIndex(info_.control_frame);
}

void PartExecutor::holdJoints(const Eigen::VectorXd& q) {
  drive_ = Drive::Joints;
  joint_goal_.resize(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) joint_goal_(i) = joints_[i] >= 0 ? q(joints_[i]) : 0.0;
  joint_start_ = joint_goal_;
  trajectory_.reset();
}

void PartExecutor::holdFrame(const Eigen::Isometry3d& world_pose) {
  drive_ = Drive::Frame;
  held_frame_ = world_pose;
  trajectory_.reset();
  const PartWeights& weights = parameters_.part_weights[static_cast<int>(part_)];
  if (position_weight_ <= 0) position_weight_ = weights.position;
  if (orientation_weight_ <= 0) orientation_weight_ = weights.orientation;
}

void PartExecutor::release() {
  drive_ = Drive::None;
  trajectory_.reset();
}

CommandStatusUpdate PartExecutor::report(CommandState state, const std::string& reason) const {
  CommandStatusUpdate update;
  update.command_id = active_id_;
  update.state = state;
  update.position_error = last_position_error_;
  update.orientation_error_deg = last_orientation_error_ / kDeg;
  update.reason = reason;
  return update;
}

void PartExecutor::startPending(double now, const RobotModel& desired, const Eigen::Isometry3d& world_to_model,
                                const FrameResolver& resolver, std::vector<CommandStatusUpdate>* updates) {
  // A command that ends at once (HOLD, or refused) lets the next queued one start in the same tick.
  for (int guard = 0; guard < 16 && queue_.active() && !queue_.started(); ++guard) {
    queue_.markStarted();
    const PartCommand command = *queue_.active();
    startCommand(command, now, desired, world_to_model, resolver, updates);
  }
}

void PartExecutor::startCommand(const PartCommand& command, double now, const RobotModel& desired,
                                const Eigen::Isometry3d& world_to_model, const FrameResolver& resolver,
                                std::vector<CommandStatusUpdate>* updates) {
  active_id_ = command.id;
  executing_ = true;
  last_position_error_ = last_orientation_error_ = 0.0;
  last_report_ = -1e9;
  correction_.setZero();
  start_time_ = now;
  hold_in_world_ = command.hold_pose_in_world;
  const PartWeights& weights = parameters_.part_weights[static_cast<int>(part_)];
  position_weight_ = command.position_weight > 0 ? command.position_weight : weights.position;
  orientation_weight_ = command.orientation_weight > 0 ? command.orientation_weight : weights.orientation;
  position_tolerance_ = command.position_tolerance > 0 ? command.position_tolerance : parameters_.position_tolerance;
  orientation_tolerance_ = (command.orientation_tolerance_deg > 0 ? command.orientation_tolerance_deg
                                                                  : parameters_.orientation_tolerance_deg) *
                           kDeg;
  const Eigen::Isometry3d model_to_world = world_to_model.inverse();

  if (command.mode == CommandMode::Hold) {
    if (isLeg(part_) && !command.hold_pose_in_world)
      release();  // the foot goes back to balance (the controller puts it down where it is)
    else if (command.hold_pose_in_world && control_link_ >= 0)
      holdFrame(model_to_world * desired.linkPose(control_link_));
    else
      holdJoints(desired.q());
    finish(CommandState::Completed, "", updates);
    return;
  }
  if (command.mode == CommandMode::Jointspace) {
    const bool hand = part_ == BodyPart::LeftHand || part_ == BodyPart::RightHand;
    orientation_tolerance_ = (command.orientation_tolerance_deg > 0 ? command.orientation_tolerance_deg
                              : hand                                ? parameters_.hand_joint_tolerance_deg
                                                                    : parameters_.joint_tolerance_deg) *
                             kDeg;
    holdJoints(desired.q());
    double largest_move = 0.0;
    for (size_t i = 0; i < joints_.size(); ++i) {
      const int j = joints_[i];
      joint_goal_(i) = std::clamp(command.joint_positions[i], desired.lowerLimits()(j), desired.upperLimits()(j));
      largest_move = std::max(largest_move, std::abs(joint_goal_(i) - joint_start_(i)));
    }
    const double duration = command.duration > 0
                                ? command.duration
                                : std::max(parameters_.min_duration, largest_move / parameters_.default_speed);
    end_time_ = now + duration;
  } else {
    if (control_link_ < 0) {
      finish(CommandState::Failed, "the robot model has no control frame '" + info_.control_frame + "'", updates);
      return;
    }
    std::vector<Eigen::Isometry3d> goals;
    for (const FramePose& waypoint : command.waypoints) {
      Eigen::Isometry3d world;
      std::string error;
      if (!resolver(waypoint, &world, &error)) {
        finish(CommandState::Failed, error, updates);
        return;
      }
      goals.push_back(world);
    }
    const Eigen::Isometry3d start = model_to_world * desired.linkPose(control_link_);
    std::vector<double> times = command.waypoint_times;
    if (command.mode == CommandMode::Taskspace) {
      double duration = command.duration;
      if (duration <= 0) {
        const double distance = (goals[0].translation() - start.translation()).norm();
        const double angle = Eigen::AngleAxisd(goals[0].linear() * start.linear().transpose()).angle();
        duration = std::max(parameters_.min_duration, std::max(distance, angle) / parameters_.default_speed);
      }
      times = {duration};
    }
    trajectory_.emplace(start, goals, times);
    drive_ = Drive::Frame;
    end_time_ = now + trajectory_->duration();
  }
  updates->push_back(executingReport(now));
  last_report_ = now;
}

CommandStatusUpdate PartExecutor::executingReport(double now) const {
  CommandStatusUpdate update = report(CommandState::Executing, "");
  update.expected_completion = expectedCompletion(now);
  return update;
}

double PartExecutor::expectedCompletion(double now) const {
  if (!executing_) return 0.0;
  return now < end_time_ ? end_time_ : now + parameters_.status_period;
}

double PartExecutor::expectedCompletionOfQueue(double now, double start_delay) const {
  const PartCommand* active = queue_.active();
  double end = now;
  if (active && queue_.started()) {
    end = std::max(now, expectedCompletion(now));
  } else if (active) {
    const double duration = nominalDuration(*active);
    if (duration < 0) return 0.0;
    end = now + start_delay + duration;
  }
  for (const PartCommand& command : queue_.queued()) {
    const double duration = nominalDuration(command);
    if (duration < 0) return 0.0;
    end += duration;
  }
  return end;
}

Eigen::Isometry3d PartExecutor::frameGoal(double now) const {
  Eigen::Isometry3d goal = trajectory_ ? trajectory_->at(now - start_time_) : held_frame_;
  goal.translation() += correction_;
  return goal;
}

void PartExecutor::contribute(double now, const Eigen::Isometry3d& world_to_model, std::vector<IkTask>* tasks,
                              std::vector<int>* task_owner, std::vector<bool>* fixed,
                              Eigen::VectorXd* fixed_position) const {
  if (drive_ == Drive::Joints) {
    const double duration = end_time_ - start_time_;
    const double s = executing_ && duration > 0 ? minimumJerk((now - start_time_) / duration) : 1.0;
    for (size_t i = 0; i < joints_.size(); ++i) {
      if (joints_[i] < 0) continue;
      (*fixed)[joints_[i]] = true;
      (*fixed_position)(joints_[i]) = joint_start_(i) + s * (joint_goal_(i) - joint_start_(i));
    }
  } else if (drive_ == Drive::Frame && control_link_ >= 0) {
    IkTask task;
    task.link = control_link_;
    task.target = world_to_model * frameGoal(now);
    switch (info_.frame_goal) {
      case FrameGoal::Pose:
        task.position_weight.setConstant(position_weight_);
        task.orientation_weight.setConstant(orientation_weight_);
        break;
      case FrameGoal::Orientation: task.orientation_weight.setConstant(orientation_weight_); break;
      case FrameGoal::HeightAndOrientation:
        task.position_weight.z() = position_weight_;
        task.orientation_weight.setConstant(orientation_weight_);
        break;
      case FrameGoal::None: return;
    }
    tasks->push_back(task);
    task_owner->push_back(static_cast<int>(part_));
  }
}

void PartExecutor::measure(const RobotModel& measured, double* position_error, double* orientation_error) const {
  *position_error = *orientation_error = 0.0;
  if (drive_ == Drive::Joints) {
    for (size_t i = 0; i < joints_.size(); ++i)
      if (joints_[i] >= 0)
        *orientation_error = std::max(*orientation_error, std::abs(joint_goal_(i) - measured.q()(joints_[i])));
    return;
  }
  if (drive_ != Drive::Frame || !trajectory_) return;
  const Eigen::Isometry3d actual = measured.linkPose(control_link_);
  const Eigen::Isometry3d& goal = trajectory_->goal();
  Eigen::Vector3d offset = goal.translation() - actual.translation();
  if (info_.frame_goal == FrameGoal::Orientation) offset.setZero();
  if (info_.frame_goal == FrameGoal::HeightAndOrientation) offset.head<2>().setZero();
  *position_error = offset.norm();
  *orientation_error = Eigen::AngleAxisd(goal.linear() * actual.linear().transpose()).angle();
}

void PartExecutor::evaluate(double now, const RobotModel& measured, const RobotModel& desired,
                            const IkTaskError* model_error, std::vector<CommandStatusUpdate>* updates) {
  if (!executing_) return;
  if (model_error) last_model_error_ = *model_error;
  measure(measured, &last_position_error_, &last_orientation_error_);
  if (now >= end_time_) {
    // The servos lag under load; an outer loop moves the goal by the remaining error.
    if (drive_ == Drive::Frame && info_.frame_goal == FrameGoal::Pose && trajectory_) {
      const Eigen::Vector3d offset = trajectory_->goal().translation() - measured.linkPose(control_link_).translation();
      correction_ += parameters_.taskspace_integral_gain * parameters_.control_period * offset;
      if (correction_.norm() > parameters_.max_taskspace_correction)
        correction_ *= parameters_.max_taskspace_correction / correction_.norm();
    }
    const bool position_ok = last_position_error_ <= position_tolerance_;
    const bool orientation_ok = last_orientation_error_ <= orientation_tolerance_;
    if (position_ok && orientation_ok) {
      finish(CommandState::Completed, "", updates);
      holdAfter(desired);
      return;
    }
    if (now >= end_time_ + parameters_.settle_time) {
      std::string reason;
      bool model_short = false;
      if (!position_ok) {
        reason = formatError("position", last_position_error_, position_tolerance_, "m");
        model_short = last_model_error_.position > position_tolerance_;
      } else {
        const char* what = drive_ == Drive::Joints ? "joint" : "orientation";
        reason = formatError(what, last_orientation_error_ / kDeg, orientation_tolerance_ / kDeg, "deg");
        model_short = drive_ == Drive::Frame && last_model_error_.orientation > orientation_tolerance_;
      }
      reason += model_short ? " (target out of reach)" : " (tracking error)";
      finish(CommandState::Failed, reason, updates);
      holdAfter(desired);
      return;
    }
  }
  if (now - last_report_ >= parameters_.status_period) {
    updates->push_back(executingReport(now));
    last_report_ = now;
  }
}

void PartExecutor::holdAfter(const RobotModel& desired) {
  if (drive_ == Drive::Frame) {
    if (keepsFrame()) {
      held_frame_ = trajectory_ ? trajectory_->goal() : held_frame_;
      trajectory_.reset();
    } else {
      holdJoints(desired.q());
    }
  } else if (drive_ == Drive::Joints) {
    joint_start_ = joint_goal_;
  }
}

void PartExecutor::finish(CommandState state, const std::string& reason, std::vector<CommandStatusUpdate>* updates) {
  updates->push_back(report(state, reason));
  executing_ = false;
  queue_.finishActive();
}

void PartExecutor::abort(double now, const std::string& id, const std::string& reason, const RobotModel& desired,
                         std::vector<CommandStatusUpdate>* updates) {
  const bool was_running = queue_.active() && queue_.started() && (id.empty() || queue_.active()->id == id);
  if (!queue_.abort(id, reason, updates) || !was_running) return;
  executing_ = false;
  // Hold where the part is now.
  if (drive_ == Drive::Frame && keepsFrame()) {
    held_frame_ = frameGoal(now);
    held_frame_.translation() -= correction_;
    trajectory_.reset();
  } else if (drive_ != Drive::None) {
    holdJoints(desired.q());
  }
}

bool PartExecutor::keepsFrame() const { return hold_in_world_ || part_ == BodyPart::Pelvis || isLeg(part_); }

}  // namespace humanoid_wbc
