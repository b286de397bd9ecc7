#include "humanoid_wbc/walking_phase_schedule.h"

#include <algorithm>

#include "humanoid_wbc/swing_trajectory.h"
#include "humanoid_wbc/walking_footstep_feasibility.h"

namespace humanoid_wbc {

double WalkingPhase::progress(double t) const {
  if (kind != Kind::Transfer || !(blendDuration() > 0.0)) return 1.0;
  return quinticBlend((t - start - hold) / blendDuration()).value;
}

Eigen::Vector2d WalkingPhase::zmpAt(double t) const {
  if (kind != Kind::Transfer) return zmp_to;
  return zmp_from + progress(t) * (zmp_to - zmp_from);
}

double WalkingPhase::shareAt(double t, double* rate) const {
  if (kind != Kind::Transfer || !(blendDuration() > 0.0)) {
    if (rate) *rate = 0.0;
    return share_to;
  }
  const Blend b = quinticBlend((t - start - hold) / blendDuration());
  if (rate) *rate = (share_to - share_from) * b.slope / blendDuration();
  return share_from + b.value * (share_to - share_from);
}

double shareOfStance(FootSide stance) { return stance == FootSide::Left ? 1.0 : 0.0; }

WalkingPhase transferPhase(const WalkingCursor& cursor, const std::deque<QueuedStep>& queue,
                           const WalkingParameters& parameters, double start, const Eigen::Vector2d& zmp, double share,
                           double duration) {
  WalkingPhase phase;
  phase.kind = WalkingPhase::Kind::Transfer;
  phase.start = start;
  phase.zmp_from = zmp;
  phase.share_from = share;
  if (cursor.step < queue.size()) {
    const FootSide stance = otherSide(queue[cursor.step].side);
    phase.zmp_to = cursor.foot[static_cast<int>(stance)];
    phase.share_to = shareOfStance(stance);
    phase.prepares_step = true;
  } else {
    phase.zmp_to = 0.5 * (cursor.foot[0] + cursor.foot[1]);
    phase.share_to = 0.5;
  }
  phase.duration = duration > 0.0 ? duration : parameters.final_transfer_duration;
  return phase;
}

void advancePhase(const WalkingParameters& parameters, const std::deque<QueuedStep>& queue, WalkingCursor& cursor) {
  const WalkingPhase finished = cursor.phase;
  switch (finished.kind) {
    case WalkingPhase::Kind::Standing: return;
    case WalkingPhase::Kind::Transfer: {
      if (cursor.step < queue.size() && !finished.prepares_step) {
        const double duration = std::max(queue[cursor.step].transfer_duration, parameters.initial_transfer_duration);
        cursor.phase =
            transferPhase(cursor, queue, parameters, finished.end(), finished.zmp_to, finished.share_to, duration);
        return;
      }
      if (cursor.step >= queue.size()) {
        WalkingPhase standing;
        standing.start = finished.end();
        standing.zmp_from = standing.zmp_to = finished.zmp_to;
        standing.share_from = standing.share_to = finished.share_to;
        cursor.phase = standing;
        return;
      }
      const QueuedStep& step = queue[cursor.step];
      WalkingPhase swing;
      swing.kind = WalkingPhase::Kind::Swing;
      swing.start = finished.end();
      swing.duration = step.swing_duration;
      swing.zmp_from = swing.zmp_to = finished.zmp_to;
      swing.share_from = swing.share_to = shareOfStance(otherSide(step.side));
      cursor.phase = swing;
      return;
    }
    case WalkingPhase::Kind::Swing: {
      const QueuedStep& landed = queue[cursor.step];
      cursor.foot[static_cast<int>(landed.side)] = landed.target.translation().head<2>();
      ++cursor.step;
      const bool more = cursor.step < queue.size();
      if (more && queue[cursor.step].settle_first) {
        cursor.phase = transferPhase(cursor, queue, parameters, finished.end(), finished.zmp_to, finished.share_to,
                                     parameters.final_transfer_duration);
        cursor.phase.prepares_step = false;
        cursor.phase.zmp_to = 0.5 * (cursor.foot[0] + cursor.foot[1]);
        cursor.phase.share_to = 0.5;
        return;
      }
      const double duration = more ? queue[cursor.step].transfer_duration : parameters.final_transfer_duration;
      cursor.phase =
          transferPhase(cursor, queue, parameters, finished.end(), finished.zmp_to, finished.share_to, duration);
      return;
    }
  }
}

}  // namespace humanoid_wbc
