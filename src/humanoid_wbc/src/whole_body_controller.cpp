#include "humanoid_wbc/whole_body_controller.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "humanoid_wbc/motion_interpolation.h"

namespace humanoid_wbc {

namespace {

// A leg command that moves the leg (HOLD only gives it back or keeps it).
bool movesLeg(const PartCommand* command) { return command && command->mode != CommandMode::Hold; }

}  // namespace

JointGains gainsFor(const std::vector<JointGains>& gains, const std::string& joint) {
  for (const JointGains& entry : gains)
    if (joint.find(entry.match) != std::string::npos) return entry;
  return JointGains{};
}

WholeBodyController::WholeBodyController(std::unique_ptr<RobotModel> model, const ControllerParameters& parameters)
    : parameters_(parameters), desired_(std::move(model)), stance_correction_(parameters.stance_correction) {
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
  for (int side = 0; side < 2; ++side) {
    const std::string prefix = side == 0 ? "left_" : "right_";
    for (const char* joint : {"ankle_pitch", "ankle_roll"}) {
      const int j = desired_->jointIndex(prefix + joint);
      if (j >= 0) ankle_joints_[side].push_back(j);
    }
  }
  sole_link_ = {desired_->linkIndex("left_sole_frame"), desired_->linkIndex("right_sole_frame")};
  for (int side = 0; side < 2; ++side)
    for (const std::string& joint : bodyPartInfo(legOf(side)).joints)
      if (desired_->jointIndex(joint) >= 0) leg_joints_[side].push_back(desired_->jointIndex(joint));
  resolver_ = [](const FramePose& pose, Eigen::Isometry3d* world, std::string* error) {
    if (pose.frame_id == "world") {
      *world = pose.pose;
      return true;
    }
    *error = "unknown frame '" + pose.frame_id + "'";
    return false;
  };
  walking_ = Locomotion::create(parameters_);
}

WholeBodyController::~WholeBodyController() = default;

bool WholeBodyController::walking() const { return walking_->isWalking(); }

void WholeBodyController::initialize(const MeasuredState& measured) {
  desired_base_ = measured.base_pose;
  desired_q_ = measured.q;
  previous_q_ = desired_q_;
  desired_velocity_ = Eigen::VectorXd::Zero(desired_q_.size());
  measured_->update(measured.base_pose, measured.q);
  for (int side = 0; side < 2; ++side) sole_reference_[side] = flattenedPose(measured_->linkPose(sole_link_[side]));
  const double sole_z = 0.5 * (sole_reference_[0].translation().z() + sole_reference_[1].translation().z());
  pelvis_height_above_soles_ = measured.base_pose.translation().z() - sole_z;
  measured_com_ = measured_->com();
  com_reference_ = measured_com_;
  com_reference_.head<2>() = 0.5 * (sole_reference_[0].translation() + sole_reference_[1].translation()).head<2>();
  for (BodyPart part : {BodyPart::LeftArm, BodyPart::RightArm, BodyPart::LeftHand, BodyPart::RightHand,
                        BodyPart::Spine, BodyPart::Neck})
    executor(part).holdJoints(home_q_);
  standOn({sole_reference_[0], sole_reference_[1]}, measured_com_);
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
  executor(command.part).queue().submit(command, &updates_);
}

void WholeBodyController::submitFootsteps(const std::string& command_id, const std::vector<PlannedFootstep>& steps,
                                          bool override_queue) {
  CommandStatusUpdate update;
  update.command_id = command_id;
  update.state = CommandState::Failed;
  if (steps.empty()) {
    update.reason = "footstep plan '" + command_id + "' has no footsteps";
  } else if (!fall_reason_.empty()) {
    update.reason = "footstep plan '" + command_id + "': " + fall_reason_;
  } else if (executor(BodyPart::LeftLeg).drive() == PartExecutor::Drive::Frame ||
             executor(BodyPart::RightLeg).drive() == PartExecutor::Drive::Frame) {
    update.reason = "footstep plan '" + command_id + "': a leg holds a taskspace command (send HOLD or stop it)";
  } else {
    if (!walking_->isWalking() && initialized_) {
      // Standing: start the plan from where the feet really are (they may have slipped), so the
      // plan's limits apply to the real stance and the model agrees with the robot.
      standOn(measuredSoles(), measured_com_);
    }
    std::vector<PlannedFootstep> planned = steps;
    for (PlannedFootstep& step : planned) step.command_id = command_id;
    update.reason = walking_->addFootsteps(planned, override_queue);
    if (!update.reason.empty()) update.reason = "footstep plan '" + command_id + "': " + update.reason;
    if (update.reason.empty()) {
      update.state = CommandState::Queued;
      pending_plans_.push_back(command_id);
      auto& final_soles = plan_final_soles_[command_id];
      for (const PlannedFootstep& step : planned) final_soles[static_cast<int>(step.side)] = step.sole_pose;
    }
  }
  updates_.push_back(update);
}

void WholeBodyController::stop(const std::vector<std::string>& command_ids) {
  std::vector<std::string> ids = command_ids;
  if (ids.empty()) ids.push_back("");
  for (const std::string& id : ids) {
    const std::string reason = id.empty() ? "stopped (stop all)" : "stopped";
    for (auto& part : executors_) part->abort(now_, id, reason, *desired_, &updates_);
    const bool plan_named =
        id.empty() || std::find(pending_plans_.begin(), pending_plans_.end(), id) != pending_plans_.end();
    if (plan_named && walking_->isWalking()) walking_->stop(reason);
  }
}

void WholeBodyController::detectFall(const MeasuredState& measured) {
  const double sole_z = 0.5 * (sole_reference_[0].translation().z() + sole_reference_[1].translation().z());
  const double height = measured.base_pose.translation().z() - sole_z;
  const double tilt_deg = std::acos(std::clamp(measured.base_pose.linear()(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
  const bool down = height < parameters_.fall_pelvis_height || tilt_deg > parameters_.fall_tilt_deg;
  if (!down) {
    fall_reason_.clear();
    return;
  }
  if (!fall_reason_.empty()) return;
  char reason[128];
  std::snprintf(reason, sizeof(reason), "the robot fell (pelvis %.2f m above the soles, tilted %.0f deg)", height,
                tilt_deg);
  fall_reason_ = reason;
  // Whatever ran did not complete as commanded: every plan and part command fails with the reason.
  for (const std::string& id : pending_plans_) {
    CommandStatusUpdate update;
    update.command_id = id;
    update.state = CommandState::Failed;
    update.reason = "footstep plan '" + id + "': " + fall_reason_;
    updates_.push_back(update);
  }
  pending_plans_.clear();
  plan_final_soles_.clear();
  stance_correction_.cancel();
  std::vector<CommandStatusUpdate> stopped;
  for (auto& part : executors_) part->abort(now_, "", fall_reason_, *desired_, &stopped);
  for (CommandStatusUpdate& update : stopped) {
    update.state = CommandState::Failed;
    updates_.push_back(update);
  }
  standOn(measuredSoles(), measured_com_);  // its plans are reported above
}

std::array<Eigen::Isometry3d, 2> WholeBodyController::measuredSoles() const {
  return {flattenedPose(measured_->linkPose(sole_link_[0])), flattenedPose(measured_->linkPose(sole_link_[1]))};
}

void WholeBodyController::standOn(const std::array<Eigen::Isometry3d, 2>& soles, const Eigen::Vector3d& com) {
  // The model's feet take these soles as they are (no offsets). The generator drops any plans
  // without reporting them: callers have, or none ran.
  for (int side = 0; side < 2; ++side) sole_offset_[side] = swing_start_offset_[side] = SoleOffset{};
  walking_->reset(soles[0], soles[1], com);
  walking_->takeEvents();
}

void WholeBodyController::shiftWeightForLiftedLeg() {
  int lifting = -1;
  for (int side = 0; side < 2; ++side) {
    PartExecutor& leg = executor(legOf(side));
    const PartCommand* next = leg.queue().active();
    if (leg.drive() == PartExecutor::Drive::Frame || movesLeg(next)) lifting = side;
  }
  const double step = parameters_.control_period / std::max(parameters_.leg_weight_shift_time, 1e-3);
  if (lifting >= 0 && !walking()) {
    standing_side_ = 1 - lifting;
    weight_shift_ = std::min(1.0, weight_shift_ + step);
  } else {
    weight_shift_ = std::max(0.0, weight_shift_ - step);
  }
  if (weight_shift_ <= 0 || standing_side_ < 0) return;
  // A leg about to lift, or lifted, has the CoM moved over the other foot first, and the
  // feed-forward moves the weight with it; a lifted foot carries none.
  const double s = minimumJerk(weight_shift_);
  com_reference_.head<2>() += s * (sole_reference_[standing_side_].translation() - com_reference_).head<2>();
  left_share_ = (1 - s) * left_share_ + s * (standing_side_ == 0 ? 1.0 : 0.0);
  if (executor(legOf(1 - standing_side_)).drive() == PartExecutor::Drive::Frame)
    sole_contact_[1 - standing_side_] = false;
}

void WholeBodyController::putDownReleasedLegs() {
  // HOLD on a lifted leg gives the foot back to balance where it now is, on the floor: the
  // standing reference restarts from the model's soles and brings the CoM back between them.
  for (int side = 0; side < 2; ++side) {
    PartExecutor& leg = executor(legOf(side));
    const bool lifted = leg.drive() == PartExecutor::Drive::Frame;
    if (leg_lifted_[side] && !lifted) {
      leg.release();
      std::array<Eigen::Isometry3d, 2> soles = {flattenedPose(desired_->linkPose(sole_link_[0])),
                                                flattenedPose(desired_->linkPose(sole_link_[1]))};
      soles[side].translation().z() = soles[1 - side].translation().z();
      Eigen::Vector3d com = measured_com_;
      com.head<2>() = soles[1 - side].translation().head<2>();
      standOn(soles, com);
      weight_shift_ = 0.0;
    }
    leg_lifted_[side] = lifted;
  }
}

void WholeBodyController::updateWalking(const MeasuredState& measured) {
  const WalkingReference& reference =
      walking_->update(measured_com_, measured_com_velocity_, parameters_.balance_enabled);
  // Stance feet first: a swing foot aims from the stance foot's reference.
  for (int side = 0; side < 2; ++side)
    if (reference.in_contact[side]) aimSwingFoot(side, true, reference);
  for (int side = 0; side < 2; ++side)
    if (!reference.in_contact[side]) aimSwingFoot(side, false, reference);
  left_share_ = reference.left_support_share;
  com_reference_ = reference.com_position;
  com_velocity_reference_ = reference.com_velocity;
  com_acceleration_reference_ = reference.com_acceleration;
  // The CoM stays over the soles where they really are.
  com_reference_.head<2>() += left_share_ * sole_offset_[0].shift + (1.0 - left_share_) * sole_offset_[1].shift;
  shiftWeightForLiftedLeg();
  applyComFeedback();
  // The walking posture is for footstep plans (the generator's own weight shifts while standing
  // keep the standing height).
  const double posture_step = parameters_.control_period / std::max(parameters_.walking_posture_time, 1e-3);
  walking_posture_ = std::clamp(walking_posture_ + (pending_plans_.empty() ? -posture_step : posture_step), 0.0, 1.0);
  for (const FootstepEvent& event : walking_->takeEvents()) {
    CommandStatusUpdate update;
    update.command_id = event.command_id;
    const bool correcting = stance_correction_.active() && stance_correction_.commandId() == event.command_id;
    if (event.kind == FootstepEvent::Kind::StepStarted && event.step_index == 0 && !correcting) {
      update.state = CommandState::Executing;
    } else if (event.kind == FootstepEvent::Kind::PlanCompleted) {
      if (correctStance(event.command_id)) continue;
      update.state = CommandState::Completed;
      auto final_soles = plan_final_soles_.find(event.command_id);
      if (final_soles != plan_final_soles_.end()) {
        const SoleError error = worstSoleError(final_soles->second, measuredSoles());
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
    if (update.state != CommandState::Executing) {
      pending_plans_.erase(std::remove(pending_plans_.begin(), pending_plans_.end(), event.command_id),
                           pending_plans_.end());
      plan_final_soles_.erase(event.command_id);
    }
    updates_.push_back(update);
  }
  (void)measured;
}

bool WholeBodyController::correctStance(const std::string& command_id) {
  const bool correcting = stance_correction_.active() && stance_correction_.commandId() == command_id;
  if (walking_->isWalking()) {
    // Another plan's steps follow at once: they decide where the feet go.
    if (correcting) stance_correction_.cancel();
    return false;
  }
  if (!correcting) {
    auto final_soles = plan_final_soles_.find(command_id);
    if (final_soles == plan_final_soles_.end()) return false;
    stance_correction_.start(command_id, final_soles->second);
  }
  const std::array<Eigen::Isometry3d, 2> soles = measuredSoles();
  std::optional<PlannedFootstep> step = stance_correction_.next(soles);
  if (step) standOn(soles, measured_com_);  // from where the feet really are, as a plan sent while standing
  for (int attempt = 0; step && attempt < 2; ++attempt) {
    if (walking_->addFootsteps({*step}, false).empty()) {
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

void WholeBodyController::aimSwingFoot(int side, bool in_contact, const WalkingReference& reference) {
  // The legs put the feet where the model has them relative to each other, not in the world: a
  // stance foot that landed a little off (or slipped) would carry every later step with it. So a
  // swing foot's model pose is its plan seen from the real stance foot: model_swing =
  // model_stance * real_stance^-1 * plan_swing. A foot keeps its offset while it stands (the
  // model never jumps); the swing blends from that offset to the new one.
  const Eigen::Isometry3d& plan = reference.sole[side];
  const int stance = 1 - side;
  if (!in_contact && sole_contact_[side]) {
    swing_since_[side] = now_;
    swing_start_offset_[side] = sole_offset_[side];
    // Taken once at lift-off, when the stance foot carries the weight: following it live would
    // make the swing foot chase every rock of the stance foot on its edges.
    const Eigen::Isometry3d real_stance = flattenedPose(measured_->linkPose(sole_link_[stance]));
    stance_to_model_[side] = sole_reference_[stance] * real_stance.inverse();
  }
  sole_contact_[side] = in_contact;
  if (!in_contact && parameters_.aim_from_measured_stance && reference.in_contact[stance]) {
    const SoleOffset target = SoleOffset::between(plan, stance_to_model_[side] * plan);
    const double s = parameters_.aim_blend_time > 0
                         ? std::clamp((now_ - swing_since_[side]) / parameters_.aim_blend_time, 0.0, 1.0)
                         : 1.0;
    sole_offset_[side] = SoleOffset::interpolated(swing_start_offset_[side], target, minimumJerk(s));
  }
  sole_reference_[side] = sole_offset_[side].applyTo(plan);
}

WholeBodyController::SoleOffset WholeBodyController::SoleOffset::between(const Eigen::Isometry3d& plan,
                                                                       const Eigen::Isometry3d& model) {
  SoleOffset offset;
  offset.shift = (model.translation() - plan.translation()).head<2>();
  offset.yaw = std::remainder(yawOf(model) - yawOf(plan), 2 * M_PI);
  return offset;
}

WholeBodyController::SoleOffset WholeBodyController::SoleOffset::interpolated(const SoleOffset& from,
                                                                            const SoleOffset& to, double s) {
  return {from.shift + s * (to.shift - from.shift), from.yaw + s * std::remainder(to.yaw - from.yaw, 2 * M_PI)};
}

Eigen::Isometry3d WholeBodyController::SoleOffset::applyTo(const Eigen::Isometry3d& sole) const {
  Eigen::Isometry3d out = sole;
  out.translation().head<2>() += shift;
  out.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * sole.linear();
  return out;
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
    if (!sole_contact_[side]) continue;
    measured_support += measured_->linkPose(sole_link_[side]).translation();
    planned_support += sole_reference_[side].translation();
    ++contacts;
  }
  if (contacts == 0) return;
  const Eigen::Vector2d lean =
      ((measured_com_ - measured_support / contacts) - (com_reference_ - planned_support / contacts)).head<2>();
  const Eigen::Vector2d lean_rate = (measured_com_velocity_ - com_velocity_reference_).head<2>();
  Eigen::Vector2d correction = -parameters_.com_feedback_gain * lean - parameters_.com_feedback_damping * lean_rate;
  if (correction.norm() > parameters_.max_com_feedback)
    correction *= parameters_.max_com_feedback / correction.norm();
  com_reference_.head<2>() += correction;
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
    sole.target = sole_reference_[side];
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
    const double sole_z = 0.5 * (sole_reference_[0].translation().z() + sole_reference_[1].translation().z());
    const double yaw0 = yawOf(sole_reference_[0]), yaw1 = yawOf(sole_reference_[1]);
    const double yaw = yaw0 + 0.5 * std::remainder(yaw1 - yaw0, 2 * M_PI);
    pelvis.target.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pelvis.target.translation().z() =
        sole_z + pelvis_height_above_soles_ - minimumJerk(walking_posture_) * parameters_.walking_pelvis_drop;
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
  updateWalking(measured);

  desired_->update(desired_base_, desired_q_);
  const Eigen::Isometry3d world_to_model = desired_base_ * measured.base_pose.inverse();
  for (auto& part : executors_) {
    // A leg moves once the weight is over the other foot (HOLD needs no weight shift).
    if (isLeg(part->part()) && movesLeg(part->queue().active()) && weight_shift_ < 1.0) continue;
    part->startPending(now_, *desired_, world_to_model, resolver_, &updates_);
  }
  putDownReleasedLegs();
  buildTasks(now_, world_to_model);

  const auto start = std::chrono::steady_clock::now();
  const std::vector<IkTaskError> errors =
      ik_->solve(tasks_, fixed_, fixed_position_, home_q_, dt, &desired_base_, &desired_q_);
  solve_us_ = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();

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
  targets->effort = Eigen::VectorXd::Zero(n);
  if (parameters_.gravity_compensation) {
    // The floor pushes on the soles with the body's weight, plus (floor_force_acceleration) what
    // accelerates the CoM along the plan: while the CoM sways over the stance foot that force
    // leans, and its sideways part loads the hip rolls (about 20 N m).
    const Eigen::Vector3d floor_force =
        desired_->mass() *
        (Eigen::Vector3d(0, 0, 9.81) + parameters_.floor_force_acceleration * com_acceleration_reference_);
    std::vector<std::pair<int, Eigen::Vector3d>> forces;
    const double share[2] = {left_share_, 1.0 - left_share_};
    for (int side = 0; side < 2; ++side)
      if (sole_contact_[side] && share[side] > 0) forces.emplace_back(sole_link_[side], share[side] * floor_force);
    targets->effort = desired_->gravityTorques(forces);
    targets->effort = targets->effort.cwiseMax(-desired_->effortLimits()).cwiseMin(desired_->effortLimits());
  }
  addSwayDamping(targets);
  addSwingInertia(targets);
  targets->kp = kp_;
  targets->kd = kd_;
}

void WholeBodyController::addSwayDamping(JointTargets* targets) const {
  // The body sways on its ankles as an inverted pendulum. Damping it with the ankle servos' kd
  // would act on the light foot (unstable at the servo rate), so the damping torque comes from
  // the measured CoM instead: its rotation rate about each stance sole, relative to the plan.
  if (parameters_.ankle_sway_damping <= 0) return;
  const Eigen::Vector3d velocity_error = measured_com_velocity_ - com_velocity_reference_;
  for (int side = 0; side < 2; ++side) {
    if (!sole_contact_[side]) continue;
    const Eigen::Vector3d r = measured_com_ - measured_->linkPose(sole_link_[side]).translation();
    const Eigen::Vector3d sway_rate = r.cross(velocity_error) / std::max(r.squaredNorm(), 1e-3);
    for (int j : ankle_joints_[side]) {
      // Joint torque acts +tau on the foot, -tau on the body: tau = D (axis . rate) resists the sway.
      const double tau = parameters_.ankle_sway_damping * measured_->jointAxis(j).dot(sway_rate);
      targets->effort(j) = std::clamp(targets->effort(j) + tau, -desired_->effortLimits()(j), desired_->effortLimits()(j));
    }
  }
}

void WholeBodyController::addSwingInertia(JointTargets* targets) {
  // The swing foot covers up to 0.5 m in half a second: without the torque that accelerates the
  // leg, the servos only push once they lag, and the foot lands behind its target.
  if (parameters_.swing_inertia_feedforward <= 0) return;
  const double dt = parameters_.control_period;
  const double blend = dt / (dt + parameters_.acceleration_filter);
  const int links = desired_->linkCount();
  if (static_cast<int>(link_com_.size()) != links) {
    link_com_.resize(links);
    for (int l = 0; l < links; ++l) link_com_[l] = desired_->linkCom(l);
    link_velocity_.assign(links, Eigen::Vector3d::Zero());
    link_acceleration_.assign(links, Eigen::Vector3d::Zero());
  }
  for (int l = 0; l < links; ++l) {
    const Eigen::Vector3d com = desired_->linkCom(l);
    const Eigen::Vector3d velocity = link_velocity_[l] + blend * ((com - link_com_[l]) / dt - link_velocity_[l]);
    link_acceleration_[l] += blend * ((velocity - link_velocity_[l]) / dt - link_acceleration_[l]);
    link_velocity_[l] = velocity;
    link_com_[l] = com;
  }
  if (sole_contact_[0] && sole_contact_[1]) return;  // the accelerations above stay current
  const Eigen::VectorXd inertial = desired_->inertialTorques(link_acceleration_);
  const Eigen::VectorXd& limit = desired_->effortLimits();
  for (int side = 0; side < 2; ++side) {
    if (sole_contact_[side]) continue;
    for (int j : leg_joints_[side])
      targets->effort(j) =
          std::clamp(targets->effort(j) + parameters_.swing_inertia_feedforward * inertial(j), -limit(j), limit(j));
  }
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
