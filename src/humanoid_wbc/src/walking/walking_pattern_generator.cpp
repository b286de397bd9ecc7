#include "humanoid_wbc/walking_pattern_generator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "humanoid_wbc/swing_trajectory.h"
#include "humanoid_wbc/walking_footstep_feasibility.h"
#include "humanoid_wbc/walking_parameter_checks.h"
#include "humanoid_wbc/walking_phase_schedule.h"
#include "humanoid_wbc/zmp_preview_controller.h"

namespace humanoid_wbc {

namespace {

constexpr double kPreviewPeriod = 0.01;   // s; the preview runs at most this often
constexpr double kHeightBandwidth = 6.0;  // rad/s of the CoM height's critically damped filter
constexpr double kTimeTolerance = 1e-9;
// Share of a transfer that starts now (not foreseen by the preview) spent holding the ZMP.
constexpr double kUnforeseenHoldFraction = 0.5;
// A ghost step holds the weight for this share of the swing it stands in for.
constexpr double kGhostHoldFraction = 1.0;

int previewSubsteps(double dt) { return std::max(1, static_cast<int>(std::lround(kPreviewPeriod / dt))); }

}  // namespace

struct WalkingPatternGenerator::Impl {
  Impl(const WalkingParameters& p, double control_dt)
      : parameters(p),
        dt(control_dt),
        substeps(previewSubsteps(control_dt)),
        preview(control_dt * previewSubsteps(control_dt), p.com_height, p.gravity, p.preview_horizon) {
    preview_buffer.resize(preview.previewLength());
  }

  WalkingParameters parameters;
  double dt;
  int substeps;
  ZmpPreviewController preview;
  std::vector<Eigen::Vector2d> preview_buffer;

  long ticks = 0;
  int substep = 0;  // control ticks since the current preview period started
  WalkingCursor cursor;
  std::deque<QueuedStep> queue;  // front: the step being prepared or in the air
  Eigen::Isometry3d sole[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  SwingTrajectory swing;
  std::vector<std::shared_ptr<WalkingPlanRecord>> awaiting_completion;
  std::vector<FootstepEvent> events;
  double com_z = 0.0, com_z_velocity = 0.0, com_z_acceleration = 0.0;
  WalkingReference reference;

  double now() const { return static_cast<double>(ticks) * dt; }
  bool swinging() const { return cursor.phase.kind == WalkingPhase::Kind::Swing; }
  // A foot in the air (a ghost step's foot stays down).
  bool footInAir() const { return swinging() && !queue.front().ghost; }
  bool realStepQueued() const {
    return std::any_of(queue.begin(), queue.end(), [](const QueuedStep& s) { return !s.ghost; });
  }

  QueuedStep resolve(const PlannedFootstep& step, int index, const std::shared_ptr<WalkingPlanRecord>& plan) const {
    QueuedStep queued;
    queued.side = step.side;
    queued.target = flattenedPose(step.sole_pose);
    queued.swing_duration = step.swing_duration > 0.0 ? step.swing_duration : parameters.default_swing_duration;
    queued.transfer_duration =
        step.transfer_duration > 0.0 ? step.transfer_duration : parameters.default_transfer_duration;
    queued.swing_height = step.swing_height > 0.0 ? step.swing_height : parameters.default_swing_height;
    queued.step_index = index;
    queued.plan = plan;
    return queued;
  }

  void emit(FootstepEvent::Kind kind, const WalkingPlanRecord& plan, int index, const std::string& reason = "") {
    FootstepEvent event;
    event.kind = kind;
    event.command_id = plan.command_id;
    event.step_index = index;
    event.reason = reason;
    events.push_back(event);
  }

  // Plans still running: those with steps queued or in the air, and those waiting for the final
  // transfer; each once, in queue order.
  std::vector<std::shared_ptr<WalkingPlanRecord>> unfinishedPlans() const {
    std::vector<std::shared_ptr<WalkingPlanRecord>> plans = awaiting_completion;
    for (const QueuedStep& step : queue)
      if (step.plan && std::find(plans.begin(), plans.end(), step.plan) == plans.end()) plans.push_back(step.plan);
    return plans;
  }

  void abort(const std::shared_ptr<WalkingPlanRecord>& plan, const std::string& reason) {
    if (plan->aborted) return;
    plan->aborted = true;
    emit(FootstepEvent::Kind::PlanAborted, *plan, plan->steps_landed, reason);
  }

  // A plan given more steps meanwhile (same command id) completes after its new last landing.
  void completeAwaiting() {
    for (const auto& plan : awaiting_completion)
      if (!plan->aborted && plan->steps_left == 0) emit(FootstepEvent::Kind::PlanCompleted, *plan, plan->steps_landed);
    awaiting_completion.clear();
  }

  // Feet after every queued step (append) or after the step in the air (override).
  void plannedStart(bool after_queue, Eigen::Isometry3d& left, Eigen::Isometry3d& right) const {
    Eigen::Isometry3d feet[2] = {sole[0], sole[1]};
    const std::size_t count = after_queue ? queue.size() : (swinging() ? 1 : 0);
    for (std::size_t i = 0; i < count && i < queue.size(); ++i) feet[static_cast<int>(queue[i].side)] = queue[i].target;
    left = feet[0];
    right = feet[1];
  }

  // A transfer toward the (new) front step beginning now from the current ZMP reference; the
  // ZMP holds first, so the preview sees the shift coming.
  void restartTransfer(double duration) {
    const double t = now();
    const Eigen::Vector2d zmp = cursor.phase.zmpAt(t);
    const double share = cursor.phase.shareAt(t);
    cursor.phase = transferPhase(cursor, queue, parameters, t, zmp, share, duration);
    cursor.phase.hold = kUnforeseenHoldFraction * cursor.phase.duration;
  }

  // Drops the steps after the one in the air (or the ghost holding the weight). When the ZMP
  // reference would then change sooner than the preview expected (the first dropped step's stance
  // is not next_stance, or nothing follows), a ghost of that step keeps the weight going where it
  // was going for a while. Returns true when the step that takes the dropped one's place must
  // settle between the feet first, as the dropped one would have.
  bool dropQueuedSteps(const FootSide* next_stance) {
    const std::size_t keep = swinging() ? 1 : 0;
    if (queue.size() <= keep) return false;
    QueuedStep ghost = queue[keep];
    for (std::size_t i = keep; i < queue.size(); ++i)
      if (queue[i].plan) --queue[i].plan->steps_left;
    queue.resize(keep);
    if (next_stance && *next_stance == otherSide(ghost.side)) return ghost.settle_first;
    Eigen::Isometry3d feet[2] = {sole[0], sole[1]};
    for (const QueuedStep& kept : queue) feet[static_cast<int>(kept.side)] = kept.target;
    ghost.target = feet[static_cast<int>(ghost.side)];
    ghost.swing_duration *= kGhostHoldFraction;
    ghost.plan = nullptr;
    ghost.ghost = true;
    queue.push_back(ghost);
    return false;
  }

  void startTransferForNewSteps() {
    if (queue.empty() || cursor.phase.kind != WalkingPhase::Kind::Standing) return;
    const QueuedStep& first = queue.front();
    restartTransfer(std::max(first.transfer_duration, parameters.initial_transfer_duration));
  }

  void advanceTo(double t) {
    while (cursor.phase.kind != WalkingPhase::Kind::Standing && t >= cursor.phase.end() - kTimeTolerance) {
      const WalkingPhase finished = cursor.phase;
      advancePhase(parameters, queue, cursor);
      if (finished.kind == WalkingPhase::Kind::Transfer && finished.prepares_step) {
        const QueuedStep& step = queue.front();
        if (step.ghost) continue;
        const int side = static_cast<int>(step.side);
        swing = SwingTrajectory(sole[side], step.target, step.swing_duration, step.swing_height);
        emit(FootstepEvent::Kind::StepStarted, *step.plan, step.step_index);
      } else if (finished.kind == WalkingPhase::Kind::Transfer) {
        completeAwaiting();  // the ZMP is back between the feet
      } else if (finished.kind == WalkingPhase::Kind::Swing) {
        land();
      }
    }
  }

  void land() {
    const QueuedStep step = queue.front();
    queue.pop_front();
    cursor.step = 0;
    sole[static_cast<int>(step.side)] = step.target;
    if (step.ghost) return;
    emit(FootstepEvent::Kind::StepLanded, *step.plan, step.step_index);
    WalkingPlanRecord& plan = *step.plan;
    --plan.steps_left;
    ++plan.steps_landed;
    if (plan.steps_left > 0 || plan.aborted) return;
    if (!realStepQueued() || queue.front().settle_first)
      awaiting_completion.push_back(step.plan);
    else
      emit(FootstepEvent::Kind::PlanCompleted, plan, plan.steps_landed);
  }

  // When plan `id` completes, from a copy of the walk moved ahead along the phase schedule (as
  // advanceTo() and land() would report it); -1 when nothing of it is pending.
  double timeLeft(const std::string& id) const {
    const double t = now();
    std::size_t last = queue.size();
    for (std::size_t i = 0; i < queue.size(); ++i)
      if (!queue[i].ghost && queue[i].plan && !queue[i].plan->aborted && queue[i].plan->command_id == id) last = i;
    if (last == queue.size()) {
      for (const auto& plan : awaiting_completion)
        if (plan->command_id == id && !plan->aborted)
          return cursor.phase.kind == WalkingPhase::Kind::Transfer ? std::max(0.0, cursor.phase.end() - t) : 0.0;
      return -1.0;
    }
    const bool follows_at_once =
        std::any_of(queue.begin() + last + 1, queue.end(), [](const QueuedStep& s) { return !s.ghost; }) &&
        !queue[last + 1].settle_first;
    WalkingCursor future = cursor;
    bool landed = false;
    for (std::size_t guard = 0; guard < 4 * queue.size() + 8; ++guard) {
      if (future.phase.kind == WalkingPhase::Kind::Standing) break;
      const WalkingPhase finished = future.phase;
      const bool landing = finished.kind == WalkingPhase::Kind::Swing && future.step == last;
      advancePhase(parameters, queue, future);
      if (landing && follows_at_once) return std::max(0.0, finished.end() - t);
      if (landed && finished.kind == WalkingPhase::Kind::Transfer && !finished.prepares_step)
        return std::max(0.0, finished.end() - t);
      landed = landed || landing;
    }
    return -1.0;
  }

  // The ZMP reference over the preview horizon, from a copy of the walk moved ahead in time.
  void fillPreview(double t) {
    WalkingCursor future = cursor;
    const double period = preview.period();
    for (std::size_t j = 0; j < preview_buffer.size(); ++j) {
      const double sample_time = t + static_cast<double>(j + 1) * period;
      while (future.phase.kind != WalkingPhase::Kind::Standing && sample_time >= future.phase.end() - kTimeTolerance)
        advancePhase(parameters, queue, future);
      preview_buffer[j] = future.phase.zmpAt(sample_time);
    }
  }

  void planPreviewPeriod() {
    const double t = now();
    fillPreview(t);
    preview.computeJerk(cursor.phase.zmpAt(t), preview_buffer);
  }

  void updateHeight() {
    const double share = cursor.phase.shareAt(now());
    const double target =
        share * sole[0].translation().z() + (1.0 - share) * sole[1].translation().z() + parameters.com_height;
    const double w = kHeightBandwidth;
    com_z_acceleration = w * w * (target - com_z) - 2.0 * w * com_z_velocity;
    com_z_velocity += com_z_acceleration * dt;
    com_z += com_z_velocity * dt;
  }

  void fillReference() {
    const double t = now();
    Eigen::Vector2d position, velocity, acceleration;
    preview.sample(substep * dt, position, velocity, acceleration);
    reference.com_position << position, com_z;
    reference.com_velocity << velocity, com_z_velocity;
    reference.com_acceleration << acceleration, com_z_acceleration;
    reference.zmp = position - (parameters.com_height / parameters.gravity) * acceleration;
    for (int side = 0; side < 2; ++side) {
      reference.sole[side] = sole[side];
      reference.in_contact[side] = true;
    }
    if (footInAir()) {
      const int side = static_cast<int>(queue.front().side);
      reference.sole[side] = swing.pose(t - cursor.phase.start);
      reference.in_contact[side] = false;
    }
    reference.left_support_share = std::clamp(cursor.phase.shareAt(t), 0.0, 1.0);
  }
};

WalkingPatternGenerator::WalkingPatternGenerator(const WalkingParameters& parameters, double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("WalkingPatternGenerator: dt must be positive");
  const std::string why = checkWalkingParameters(parameters);
  if (!why.empty()) throw std::invalid_argument("WalkingPatternGenerator: " + why);
  impl_ = std::make_unique<Impl>(parameters, dt);
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity(), right = Eigen::Isometry3d::Identity();
  left.translation().y() = parameters.nominal_step_width / 2;
  right.translation().y() = -parameters.nominal_step_width / 2;
  reset(left, right, Eigen::Vector3d(0, 0, parameters.com_height));
}

WalkingPatternGenerator::~WalkingPatternGenerator() = default;
WalkingPatternGenerator::WalkingPatternGenerator(WalkingPatternGenerator&&) noexcept = default;
WalkingPatternGenerator& WalkingPatternGenerator::operator=(WalkingPatternGenerator&&) noexcept = default;

void WalkingPatternGenerator::reset(const Eigen::Isometry3d& left_sole, const Eigen::Isometry3d& right_sole,
                                    const Eigen::Vector3d& com) {
  Impl& m = *impl_;
  for (const auto& plan : m.unfinishedPlans()) m.abort(plan, "walking reset");
  m.queue.clear();
  m.awaiting_completion.clear();
  m.sole[0] = left_sole;
  m.sole[1] = right_sole;
  m.cursor = WalkingCursor();
  m.cursor.foot[0] = left_sole.translation().head<2>();
  m.cursor.foot[1] = right_sole.translation().head<2>();
  m.cursor.phase.start = m.now();
  m.cursor.phase.zmp_from = m.cursor.phase.zmp_to = 0.5 * (m.cursor.foot[0] + m.cursor.foot[1]);
  m.preview.reset(com.head<2>());
  // A CoM away from the feet's middle is brought there like a final transfer from where it is.
  if ((com.head<2>() - m.cursor.phase.zmp_to).norm() > 1e-3) {
    m.cursor.phase.zmp_from = m.cursor.phase.zmp_to = com.head<2>();
    m.restartTransfer(m.parameters.final_transfer_duration);
  }
  m.com_z = com.z();
  m.com_z_velocity = m.com_z_acceleration = 0.0;
  m.substep = 0;
  m.planPreviewPeriod();
  m.fillReference();
}

std::string WalkingPatternGenerator::addFootsteps(const std::vector<PlannedFootstep>& steps, bool override_queue) {
  Impl& m = *impl_;
  Eigen::Isometry3d left, right;
  m.plannedStart(!override_queue, left, right);
  const std::string why = checkFootstepPlan(m.parameters, left, right, steps);
  if (!why.empty()) return why;

  std::vector<std::shared_ptr<WalkingPlanRecord>> plans;  // by command id, for this call
  auto recordFor = [&](const std::string& id) {
    for (const auto& plan : plans)
      if (plan->command_id == id) return plan;
    std::shared_ptr<WalkingPlanRecord> plan;
    for (const auto& running : m.unfinishedPlans())
      if (running->command_id == id && !running->aborted) plan = running;
    if (!plan) {
      plan = std::make_shared<WalkingPlanRecord>();
      plan->command_id = id;
    }
    plans.push_back(plan);
    return plan;
  };

  // Steps arriving while the last one is in the air (or a ghost holds the weight) would change
  // the weight shift right after it, too soon for the preview: the shift back between the feet
  // goes ahead first.
  bool settle_first = m.swinging() && m.queue.size() == 1;
  if (override_queue) {
    std::vector<std::shared_ptr<WalkingPlanRecord>> dropped;
    for (std::size_t i = m.swinging() ? 1 : 0; i < m.queue.size(); ++i)
      if (m.queue[i].plan && std::find(dropped.begin(), dropped.end(), m.queue[i].plan) == dropped.end())
        dropped.push_back(m.queue[i].plan);
    const FootSide next_stance = otherSide(steps.front().side);
    settle_first = m.dropQueuedSteps(&next_stance) || settle_first;
    const std::string new_id = steps.front().command_id;
    for (const auto& plan : dropped) {
      const bool continued = std::any_of(steps.begin(), steps.end(),
                                         [&](const PlannedFootstep& s) { return s.command_id == plan->command_id; });
      if (!continued) m.abort(plan, "replaced by plan '" + new_id + "'");
    }
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto plan = recordFor(steps[i].command_id);
    ++plan->steps_left;
    m.queue.push_back(m.resolve(steps[i], static_cast<int>(i), plan));
  }
  if (settle_first) m.queue[m.queue.size() - steps.size()].settle_first = true;
  m.startTransferForNewSteps();
  return "";
}

void WalkingPatternGenerator::stop(const std::string& reason) {
  Impl& m = *impl_;
  for (const auto& plan : m.unfinishedPlans()) m.abort(plan, reason);
  m.awaiting_completion.clear();
  m.dropQueuedSteps(nullptr);
}

const WalkingReference& WalkingPatternGenerator::update() {
  Impl& m = *impl_;
  ++m.ticks;
  if (++m.substep >= m.substeps) {
    m.preview.advance();
    m.substep = 0;
  }
  m.advanceTo(m.now());
  if (m.substep == 0) m.planPreviewPeriod();
  m.updateHeight();
  m.fillReference();
  return m.reference;
}

const WalkingReference& WalkingPatternGenerator::reference() const { return impl_->reference; }

bool WalkingPatternGenerator::isWalking() const {
  return impl_->cursor.phase.kind != WalkingPhase::Kind::Standing || !impl_->queue.empty();
}

std::vector<FootstepEvent> WalkingPatternGenerator::takeEvents() {
  std::vector<FootstepEvent> events;
  events.swap(impl_->events);
  return events;
}

const WalkingParameters& WalkingPatternGenerator::parameters() const { return impl_->parameters; }

Eigen::Matrix<double, 6, 1> WalkingPatternGenerator::soleVelocity(FootSide side) const {
  const Impl& m = *impl_;
  if (!m.footInAir() || m.queue.front().side != side) return Eigen::Matrix<double, 6, 1>::Zero();
  return m.swing.velocity(m.now() - m.cursor.phase.start);
}

Eigen::Vector2d WalkingPatternGenerator::plannedZmp() const { return impl_->cursor.phase.zmpAt(impl_->now()); }

double WalkingPatternGenerator::time() const { return impl_->now(); }

double WalkingPatternGenerator::plannedTimeLeft(const std::string& command_id) const {
  return impl_->timeLeft(command_id);
}

int WalkingPatternGenerator::queuedStepCount() const {
  const auto& queue = impl_->queue;
  const int waiting =
      static_cast<int>(std::count_if(queue.begin(), queue.end(), [](const QueuedStep& s) { return !s.ghost; }));
  return waiting - (impl_->footInAir() ? 1 : 0);
}

}  // namespace humanoid_wbc
