#include "humanoid_wbc/whole_body_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "humanoid_wbc/balance_monitor.h"
#include "humanoid_wbc/fall_monitor.h"
#include "humanoid_wbc/feed_forward.h"
#include "humanoid_wbc/motion_interpolation.h"
#include "humanoid_wbc/walking_coordinator.h"
#include "humanoid_wbc/walking_posture.h"
#include "humanoid_wbc/weight_shift.h"

namespace humanoid_wbc {

namespace {

// A leg command that moves the leg (HOLD only gives it back or keeps it).
bool movesLeg(const PartCommand* command) { return command && command->mode != CommandMode::Hold; }

}  // namespace

WholeBodyController::WholeBodyController(std::unique_ptr<RobotModel> model, const ControllerParameters& parameters)
    : parameters_(parameters), desired_(std::move(model)) {
  measured_ = std::make_unique<RobotModel>(*desired_);
  ik_ = std::make_unique<WholeBodyIk>(desired_.get(), parameters_.ik);
  for (int p = 0; p < kBodyPartCount; ++p)
    executors_.push_back(std::make_unique<PartExecutor>(static_cast<BodyPart>(p), *desired_, parameters_));
  const int n = desired_->jointCount();
  home_q_ = Eigen::VectorXd::Zero(n);
  for (const auto& [name, value] : parameters_.home_pose) {
    const int j = desired_->jointIndex(name);
    if (j >= 0) home_q_(j) = value;
  }
  kp_.resize(n);
  kd_.resize(n);
  for (int j = 0; j < n; ++j) {
    const JointGains gains = gainsFor(parameters_.gains, desired_->jointNames()[j]);
    kp_(j) = gains.kp;
    kd_(j) = gains.kd;
  }
  walking_kp_ = kp_;
  walking_kd_ = kd_;
  for (int j = 0; j < n; ++j) {
    if (const auto gains = matchingGains(parameters_.walking_gains, desired_->jointNames()[j])) {
      walking_kp_(j) = gains->kp;
      walking_kd_(j) = gains->kd;
    }
  }
  sole_link_ = {desired_->linkIndex("left_sole_frame"), desired_->linkIndex("right_sole_frame")};
  for (BodyPart arm : {BodyPart::LeftArm, BodyPart::RightArm})
    for (const std::string& joint : bodyPartInfo(arm).joints)  // shoulders and elbows: the wrists push little
      if (joint.find("wrist") == std::string::npos && desired_->jointIndex(joint) >= 0)
        arm_joints_.push_back(desired_->jointIndex(joint));
  resolver_ = [](const FramePose& pose, Eigen::Isometry3d* world, std::string* error) {
    if (pose.frame_id == "world") {
      *world = pose.pose;
      return true;
    }
    *error = "unknown frame '" + pose.frame_id + "'";
    return false;
  };
  walking_ = std::make_unique<WalkingCoordinator>(parameters_);
  fall_ = std::make_unique<FallMonitor>(parameters_.fall_pelvis_height, parameters_.fall_tilt_deg);
  weight_shift_ = std::make_unique<WeightShift>(parameters_.control_period, parameters_.leg_weight_shift_time);
  posture_ = std::make_unique<WalkingPosture>(parameters_.control_period, parameters_.walking_pelvis_drop,
                                              parameters_.walking_posture_time);
  feed_forward_ = std::make_unique<FeedForward>(*desired_, parameters_);
  balance_ = std::make_unique<BalanceMonitor>(*desired_, parameters_.control_period, 0.02);
}

WholeBodyController::~WholeBodyController() = default;

bool WholeBodyController::walking() const { return walking_->walking(); }

const std::string& WholeBodyController::fallen() const { return fall_->reason(); }

Eigen::Isometry3d WholeBodyController::soleReference(FootSide side) const {
  return walking_->feet().sole(static_cast<int>(side));
}

void WholeBodyController::initialize(const MeasuredState& measured) {
  desired_base_ = measured.base_pose;
  desired_q_ = measured.q;
  previous_q_ = desired_q_;
  desired_velocity_ = Eigen::VectorXd::Zero(desired_q_.size());
  measured_->update(measured.base_pose, measured.q);
  const std::array<Eigen::Isometry3d, 2> soles = measuredSoles();
  walking_->feet().initialize(soles);
  pelvis_height_above_soles_ = measured.base_pose.translation().z() - soleHeight();
  measured_com_ = measured_->com();
  com_reference_ = measured_com_;
  com_reference_.head<2>() = 0.5 * (soles[0].translation() + soles[1].translation()).head<2>();
  for (BodyPart part : {BodyPart::LeftArm, BodyPart::RightArm, BodyPart::LeftHand, BodyPart::RightHand, BodyPart::Spine,
                        BodyPart::Neck})
    executor(part).holdJoints(home_q_);
  walking_->standOn(soles, measured_com_);
  initialized_ = true;
}

void WholeBodyController::submit(const PartCommand& command) {
  const std::string problem = validateCommand(command);
  CommandStatusUpdate refusal;
  refusal.command_id = command.id;
  refusal.state = CommandState::Failed;
  if (!problem.empty()) {
    refusal.reason = problem;
    updates_.push_back(refusal);
    return;
  }
  if (isLeg(command.part) && walking()) {
    refusal.reason = "command '" + command.id + "': " + bodyPartInfo(command.part).name + " is walking";
    updates_.push_back(refusal);
    return;
  }
  PartExecutor& part = executor(command.part);
  const size_t first = updates_.size();
  part.queue().submit(command, &updates_);
  // A leg's next command waits for the weight shift.
  const double start_delay = isLeg(command.part) ? weight_shift_->timeLeft() : 0.0;
  for (size_t i = first; i < updates_.size(); ++i)
    if (updates_[i].state == CommandState::Queued && updates_[i].command_id == command.id)
      updates_[i].expected_completion = part.expectedCompletionOfQueue(now_, start_delay);
}

void WholeBodyController::submitFootsteps(const std::string& command_id, const std::vector<PlannedFootstep>& steps,
                                          bool override_queue) {
  CommandStatusUpdate update;
  update.command_id = command_id;
  update.state = CommandState::Failed;
  if (steps.empty()) {
    update.reason = "footstep plan '" + command_id + "' has no footsteps";
  } else if (!fallen().empty()) {
    update.reason = "footstep plan '" + command_id + "': " + fallen();
  } else if (executor(BodyPart::LeftLeg).drive() == PartExecutor::Drive::Frame ||
             executor(BodyPart::RightLeg).drive() == PartExecutor::Drive::Frame) {
    update.reason = "footstep plan '" + command_id + "': a leg holds a taskspace command (send HOLD or stop it)";
  } else {
    if (!walking() && initialized_) {
      // Standing: start the plan from where the feet really are (they may have slipped), so the
      // plan's limits apply to the real stance and the model agrees with the robot.
      walking_->standOn(measuredSoles(), measured_com_);
    }
    update = walking_->submit(now_, command_id, steps, override_queue);
  }
  updates_.push_back(update);
}

void WholeBodyController::stop(const std::vector<std::string>& command_ids) {
  std::vector<std::string> ids = command_ids;
  if (ids.empty()) ids.push_back("");
  for (const std::string& id : ids) {
    const std::string reason = id.empty() ? "stopped (stop all)" : "stopped";
    for (auto& part : executors_) part->abort(now_, id, reason, *desired_, &updates_);
    walking_->stop(id, reason);
  }
}

void WholeBodyController::detectFall(const MeasuredState& measured) {
  if (!fall_->update(measured.base_pose, soleHeight())) return;
  // Whatever ran did not complete as commanded: every plan and part command fails with the reason.
  walking_->failAll(fall_->reason(), &updates_);
  std::vector<CommandStatusUpdate> stopped;
  for (auto& part : executors_) part->abort(now_, "", fall_->reason(), *desired_, &stopped);
  for (CommandStatusUpdate& update : stopped) {
    update.state = CommandState::Failed;
    updates_.push_back(update);
  }
  walking_->standOn(measuredSoles(), measured_com_);  // its plans are reported above
}

std::array<Eigen::Isometry3d, 2> WholeBodyController::measuredSoles() const {
  return {flattenedPose(measured_->linkPose(sole_link_[0])), flattenedPose(measured_->linkPose(sole_link_[1]))};
}

double WholeBodyController::soleHeight() const {
  return 0.5 * (walking_->feet().sole(0).translation().z() + walking_->feet().sole(1).translation().z());
}

void WholeBodyController::shiftWeightForLiftedLeg() {
  int lifting = -1;
  for (int side = 0; side < 2; ++side) {
    PartExecutor& leg = executor(legOf(side));
    if (leg.drive() == PartExecutor::Drive::Frame || movesLeg(leg.queue().active())) lifting = side;
  }
  weight_shift_->update(lifting, walking());
  const int standing = weight_shift_->standingSide();
  if (standing < 0) return;
  weight_shift_->apply(walking_->feet().sole(standing).translation(), &com_reference_, &left_share_);
  if (executor(legOf(1 - standing)).drive() == PartExecutor::Drive::Frame) walking_->feet().liftOff(1 - standing);
}

void WholeBodyController::putDownReleasedLegs() {
  // HOLD on a lifted leg gives the foot back to balance where it now is, on the floor: the
  // standing reference restarts from the model's soles and brings the CoM back between them.
  for (int side = 0; side < 2; ++side) {
    PartExecutor& leg = executor(legOf(side));
    if (!weight_shift_->released(side, leg.drive() == PartExecutor::Drive::Frame)) continue;
    leg.release();
    std::array<Eigen::Isometry3d, 2> soles = {flattenedPose(desired_->linkPose(sole_link_[0])),
                                              flattenedPose(desired_->linkPose(sole_link_[1]))};
    soles[side].translation().z() = soles[1 - side].translation().z();
    Eigen::Vector3d com = measured_com_;
    com.head<2>() = soles[1 - side].translation().head<2>();
    walking_->standOn(soles, com);
    weight_shift_->restart();
  }
}

void WholeBodyController::updateWalking() {
  const std::array<Eigen::Isometry3d, 2> soles = measuredSoles();
  const WalkingReference& reference = walking_->track(now_, measured_com_, measured_com_velocity_, soles);
  left_share_ = reference.left_support_share;
  com_reference_ = reference.com_position;
  com_velocity_reference_ = reference.com_velocity;
  com_acceleration_reference_ = reference.com_acceleration;
  // The CoM stays over the soles where they really are.
  com_reference_.head<2>() += walking_->feet().comShift(left_share_);
  shiftWeightForLiftedLeg();
  compensateHandForces();
  applyComFeedback();
  posture_->update(walking_->plansRunning());
  walking_->report(now_, soles, measured_com_, &updates_);
}

void WholeBodyController::applyComFeedback() {
  // The servos let the body lean (ankle and hip compliance), so the measured CoM strays from the
  // plan. Commanding the model's CoM the other way by a share of that error (and of its rate)
  // stiffens and damps the lean through the joint servos. Errors are taken relative to the soles
  // in contact, so feet that slipped do not read as a lean.
  if (parameters_.com_feedback_gain <= 0 && parameters_.com_feedback_damping <= 0) return;
  Eigen::Vector3d measured_support = Eigen::Vector3d::Zero(), planned_support = Eigen::Vector3d::Zero();
  int contacts = 0;
  for (int side = 0; side < 2; ++side) {
    if (!walking_->feet().inContact(side)) continue;
    measured_support += measured_->linkPose(sole_link_[side]).translation();
    planned_support += walking_->feet().sole(side).translation();
    ++contacts;
  }
  if (contacts == 0) return;
  const Eigen::Vector2d lean =
      ((measured_com_ - measured_support / contacts) - (com_reference_ - planned_support / contacts)).head<2>();
  const Eigen::Vector2d lean_rate = (measured_com_velocity_ - com_velocity_reference_).head<2>();
  Eigen::Vector2d correction = -parameters_.com_feedback_gain * lean - parameters_.com_feedback_damping * lean_rate;
  if (correction.norm() > parameters_.max_com_feedback) correction *= parameters_.max_com_feedback / correction.norm();
  com_reference_.head<2>() += correction;
}

void WholeBodyController::compensateHandForces() {
  // A force F on a hand at height h above the soles moves the ZMP by (h F_xy - d_xy F_z) / (m g)
  // (d: the hand's horizontal offset from the CoM). Moving the CoM reference the other way by as
  // much keeps the ZMP where the reference puts it: the body leans against a held door instead of
  // the ankles' servos taking it up until the feet rock. Forces within the deadband (the arms'
  // own motion, the estimate's noise) count for nothing; the offset follows with a lag, decays
  // when the hand lets go, and stays off while walking.
  BalanceSample& sample = balance_->sample();
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  if (parameters_.hand_force_compensation > 0 && !walking()) {
    const double weight = desired_->mass() * 9.81;
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3d force = sample.hand_force[side];
      const double magnitude = force.norm();
      if (magnitude <= parameters_.hand_force_deadband) continue;
      force *= 1.0 - parameters_.hand_force_deadband / magnitude;
      const Eigen::Vector3d hand = sample.hand_position[side];
      const double height = hand.z() - soleHeight();
      const Eigen::Vector2d lever = hand.head<2>() - com_reference_.head<2>();
      target -= (height * force.head<2>() - lever * force.z()) / weight;
    }
    target *= parameters_.hand_force_compensation;
    if (target.norm() > parameters_.max_hand_force_offset) target *= parameters_.max_hand_force_offset / target.norm();
  }
  const double dt = parameters_.control_period;
  hand_force_offset_ += dt / (dt + parameters_.hand_force_filter) * (target - hand_force_offset_);
  com_reference_.head<2>() += hand_force_offset_;
  sample.com_offset = hand_force_offset_;
}

void WholeBodyController::limitArmServoErrors(const Eigen::VectorXd& measured_q) {
  // The servos push an arm with kp times its error: bounding the error bounds the push, so an
  // arm held back (a door blocked by the robot's own body, a goal past what the door allows)
  // presses with a bounded force while the IK still says where the hand should go.
  const double bound = parameters_.arm_max_joint_error;
  if (bound <= 0 || measured_q.size() != desired_q_.size()) return;
  for (int j : arm_joints_) desired_q_(j) = std::clamp(desired_q_(j), measured_q(j) - bound, measured_q(j) + bound);
}

void WholeBodyController::buildTasks(double now, const Eigen::Isometry3d& world_to_model) {
  tasks_.clear();
  task_owner_.clear();
  const int n = desired_->jointCount();
  fixed_.assign(n, false);
  fixed_position_ = desired_q_;
  const bool leg_commanded[2] = {executor(BodyPart::LeftLeg).drive() == PartExecutor::Drive::Frame,
                                 executor(BodyPart::RightLeg).drive() == PartExecutor::Drive::Frame};
  for (int side = 0; side < 2; ++side) {
    if (leg_commanded[side]) continue;
    IkTask sole;
    sole.link = sole_link_[side];
    sole.target = walking_->feet().sole(side);
    sole.position_weight.setConstant(parameters_.sole_weight);
    sole.orientation_weight.setConstant(parameters_.sole_orientation_weight);
    tasks_.push_back(sole);
    task_owner_.push_back(-1);
  }
  IkTask com;
  com.link = -1;
  com.target.translation() = com_reference_;
  com.position_weight << parameters_.com_weight, parameters_.com_weight, 0.0;
  tasks_.push_back(com);
  task_owner_.push_back(-1);
  if (executor(BodyPart::Pelvis).drive() == PartExecutor::Drive::None) {
    IkTask pelvis;
    pelvis.link = 0;
    const double yaw0 = yawOf(walking_->feet().sole(0)), yaw1 = yawOf(walking_->feet().sole(1));
    const double yaw = yaw0 + 0.5 * std::remainder(yaw1 - yaw0, 2 * M_PI);
    pelvis.target.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pelvis.target.translation().z() = soleHeight() + pelvis_height_above_soles_ - posture_->pelvisDrop();
    pelvis.position_weight.z() = parameters_.pelvis_height_weight;
    pelvis.orientation_weight.setConstant(parameters_.pelvis_orientation_weight);
    tasks_.push_back(pelvis);
    task_owner_.push_back(-1);
  }
  for (auto& part : executors_) {
    // Legs, pelvis: world goals as they are (the feet are the world anchor); upper body: goals
    // relative to the measured pelvis, so the hands land where asked despite base offsets.
    const BodyPart p = part->part();
    const bool anchored = isLeg(p) || p == BodyPart::Pelvis;
    part->contribute(now, anchored ? Eigen::Isometry3d::Identity() : world_to_model, &tasks_, &task_owner_, &fixed_,
                     &fixed_position_);
  }
  leashHandGoals(world_to_model);
}

void WholeBodyController::leashHandGoals(const Eigen::Isometry3d& world_to_model) {
  const double lead = parameters_.arm_max_goal_lead;
  if (lead <= 0) return;
  for (size_t t = 0; t < tasks_.size(); ++t) {
    const int owner = task_owner_[t];
    if (owner != static_cast<int>(BodyPart::LeftArm) && owner != static_cast<int>(BodyPart::RightArm)) continue;
    if (tasks_[t].link < 0) continue;
    const Eigen::Vector3d hand = world_to_model * measured_->linkPose(tasks_[t].link).translation();
    const Eigen::Vector3d ahead = tasks_[t].target.translation() - hand;
    if (ahead.norm() > lead) tasks_[t].target.translation() = hand + ahead * (lead / ahead.norm());
  }
}

void WholeBodyController::update(const MeasuredState& measured, JointTargets* targets) {
  if (!initialized_) initialize(measured);
  const double dt = parameters_.control_period;
  now_ = measured.time;
  measured_->update(measured.base_pose, measured.q);
  const Eigen::Vector3d com = measured_->com();
  const double blend = dt / (dt + parameters_.com_velocity_filter);
  measured_com_velocity_ += blend * ((com - measured_com_) / dt - measured_com_velocity_);
  measured_com_ = com;
  detectFall(measured);
  balance_->update(now_, *measured_, measured.effort, measured_com_velocity_, soleHeight());
  updateWalking();
  BalanceSample& sample = balance_->sample();
  sample.com_reference = com_reference_;
  sample.soles = measuredSoles();
  for (int side = 0; side < 2; ++side) sample.in_contact[side] = walking_->feet().inContact(side);

  desired_->update(desired_base_, desired_q_);
  const Eigen::Isometry3d world_to_model = desired_base_ * measured.base_pose.inverse();
  for (auto& part : executors_) {
    // A leg moves once the weight is over the other foot (HOLD needs no weight shift).
    if (isLeg(part->part()) && movesLeg(part->queue().active()) && !weight_shift_->done()) continue;
    part->startPending(now_, *desired_, world_to_model, resolver_, &updates_);
  }
  putDownReleasedLegs();
  buildTasks(now_, world_to_model);

  const auto start = std::chrono::steady_clock::now();
  const std::vector<IkTaskError> errors =
      ik_->solve(tasks_, fixed_, fixed_position_, home_q_, dt, &desired_base_, &desired_q_);
  solve_us_ = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  limitArmServoErrors(measured.q);

  desired_->update(desired_base_, desired_q_);
  for (auto& part : executors_) {
    const IkTaskError* error = nullptr;
    for (size_t t = 0; t < task_owner_.size(); ++t)
      if (task_owner_[t] == static_cast<int>(part->part())) error = &errors[t];
    part->evaluate(now_, *measured_, *desired_, error, &updates_);
  }
  fillTargets(targets);
}

void WholeBodyController::fillTargets(JointTargets* targets) {
  const int n = desired_->jointCount();
  const double dt = parameters_.control_period;
  targets->position = desired_q_;
  // Smoothed: the IK's per-tick steps are noisy at the servo's derivative gain.
  desired_velocity_ += 0.2 * ((desired_q_ - previous_q_) / dt - desired_velocity_);
  previous_q_ = desired_q_;
  targets->velocity = parameters_.velocity_feedforward ? desired_velocity_ : Eigen::VectorXd::Zero(n);
  FeedForwardInput input;
  input.left_share = left_share_;
  for (int side = 0; side < 2; ++side) input.in_contact[side] = walking_->feet().inContact(side);
  input.com_velocity_reference = com_velocity_reference_;
  input.com_acceleration_reference = com_acceleration_reference_;
  input.measured_com = measured_com_;
  input.measured_com_velocity = measured_com_velocity_;
  targets->effort = feed_forward_->torques(*desired_, *measured_, input);
  // The walking gains come in and go out with the walking posture, so they never jump.
  const double walking_share = minimumJerk(posture_->blend());
  targets->kp = kp_ + walking_share * (walking_kp_ - kp_);
  targets->kd = kd_ + walking_share * (walking_kd_ - kd_);
}

void WholeBodyController::homeTargets(JointTargets* targets) const {
  const int n = desired_->jointCount();
  targets->position = home_q_;
  targets->velocity = Eigen::VectorXd::Zero(n);
  targets->effort = Eigen::VectorXd::Zero(n);
  targets->kp = kp_;
  targets->kd = kd_;
}

std::vector<CommandStatusUpdate> WholeBodyController::takeStatusUpdates() {
  std::vector<CommandStatusUpdate> out;
  out.swap(updates_);
  return out;
}

}  // namespace humanoid_wbc
