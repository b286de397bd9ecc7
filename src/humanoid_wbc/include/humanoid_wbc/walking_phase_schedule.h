#pragma once
// The walking timeline: standing, double-support transfers and single-support swings, each with
// its ZMP reference and weight distribution. One rule (advancePhase) says what follows a phase,
// so the generator's own state machine and the preview of the future ZMP never disagree.

#include <deque>
#include <limits>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

// One plan (command id) while it runs: the steps it still has queued or in the air.
struct WalkingPlanRecord {
  std::string command_id;
  int steps_left = 0;
  int steps_landed = 0;
  bool aborted = false;
};

// A footstep as queued: timing resolved from the defaults, pose flattened to x, y, z, yaw.
struct QueuedStep {
  FootSide side = FootSide::Left;
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  double swing_duration = 0.0;
  double transfer_duration = 0.0;
  double swing_height = 0.0;
  int step_index = 0;                       // within its plan
  std::shared_ptr<WalkingPlanRecord> plan;  // none for a ghost
  // A ghost step shifts the weight and holds it like a real step would, but its foot never lifts
  // (no events either). A stop or an override puts one where the old plan's next step was, so
  // the ZMP reference stays what the preview already followed and changes only later.
  bool ghost = false;
  // Queued while the step before it was already in the air as the last one: the weight first goes
  // back between the feet as the preview had foreseen, then on toward this step's stance.
  bool settle_first = false;
};

struct WalkingPhase {
  enum class Kind { Standing, Transfer, Swing };
  Kind kind = Kind::Standing;
  double start = 0.0;
  double duration = std::numeric_limits<double>::infinity();
  // The ZMP reference moves smoothly from zmp_from to zmp_to over a transfer and stays put
  // otherwise; the left foot's share of the weight moves along with it.
  Eigen::Vector2d zmp_from = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp_to = Eigen::Vector2d::Zero();
  double share_from = 0.5;
  double share_to = 0.5;
  // A transfer toward the stance of the step at the cursor (then that step swings); otherwise a
  // transfer back between the feet (then it stands, or a transfer toward a newly queued step).
  bool prepares_step = false;
  // s at the start of a transfer during which the ZMP stays at zmp_from. A transfer that begins
  // now (from standing, or re-planned) holds first, so the preview control sees the ZMP move
  // ahead of time instead of having to jerk the CoM at once.
  double hold = 0.0;

  double end() const { return start + duration; }
  double progress(double t) const;  // blend value 0..1 at time t
  double blendDuration() const { return duration - hold; }
  Eigen::Vector2d zmpAt(double t) const;
  double shareAt(double t, double* rate = nullptr) const;  // rate: d share / dt
};

// Where a walk stands: its phase, the planted feet (sole origins, x y), and the queue index of
// the step being prepared (Transfer) or in the air (Swing).
struct WalkingCursor {
  WalkingPhase phase;
  Eigen::Vector2d foot[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::size_t step = 0;
};

double shareOfStance(FootSide stance);  // 1 when the left foot carries all the weight

// A double-support transfer starting at `start` from (zmp, share) toward the stance of
// queue[cursor.step] (or back between the feet when the queue is done); a non-positive duration
// takes the final transfer duration.
WalkingPhase transferPhase(const WalkingCursor& cursor, const std::deque<QueuedStep>& queue,
                           const WalkingParameters& parameters, double start, const Eigen::Vector2d& zmp, double share,
                           double duration);

// Replaces cursor.phase by the one that follows it; a landing swing also moves the foot and
// advances cursor.step. A step queued while the weight went back between the feet starts with a
// transfer of at least initial_transfer_duration.
void advancePhase(const WalkingParameters& parameters, const std::deque<QueuedStep>& queue, WalkingCursor& cursor);

}  // namespace humanoid_wbc
