#include "behavior_nodes_plugins/turn_walk_turn_planner.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

namespace {

// Closer than this the goal counts as reached: no walking phase, no squaring step.
constexpr double kPositionTolerance = 0.01;           // m
constexpr double kYawTolerance = 1.0 * M_PI / 180.0;  // rad

FootSide other(FootSide side) { return side == FootSide::Left ? FootSide::Right : FootSide::Left; }

Eigen::Vector2d positionOf(const GroundPose& pose) { return {pose.x, pose.y}; }

bool near(const GroundPose& a, const GroundPose& b) {
  return (positionOf(a) - positionOf(b)).norm() <= kPositionTolerance &&
         std::abs(wrapAngle(a.yaw - b.yaw)) <= kYawTolerance;
}

// Keeps the feet where the plan has put them and strictly alternates them.
class StepSequence {
 public:
  StepSequence(const GroundPose& left, const GroundPose& right, double width) : width_(width) {
    feet_[0] = left;
    feet_[1] = right;
  }

  void setFirstFoot(FootSide side) {
    if (steps_.empty()) next_ = side;
  }
  FootSide nextFoot() const { return next_; }
  const GroundPose& foot(FootSide side) const { return feet_[side == FootSide::Left ? 0 : 1]; }

  void step(FootSide side, const GroundPose& sole) {
    steps_.push_back({side, sole});
    feet_[side == FootSide::Left ? 0 : 1] = sole;
    next_ = other(side);
  }
  // Both feet into the stance, the next foot first.
  void placeStance(const GroundPose& stance) {
    const FootSide first = next_;
    step(first, soleInStance(stance, first, width_));
    step(other(first), soleInStance(stance, other(first), width_));
  }
  bool squaredAt(const GroundPose& stance) const {
    return near(foot(FootSide::Left), soleInStance(stance, FootSide::Left, width_)) &&
           near(foot(FootSide::Right), soleInStance(stance, FootSide::Right, width_));
  }

  std::vector<PlannedStep> steps_;

 private:
  double width_;
  GroundPose feet_[2];
  FootSide next_ = FootSide::Left;
};

// Turns in place about position from heading `from` to `to`, each step within max_yaw.
void turnInPlace(StepSequence& sequence, const Eigen::Vector2d& position, double from, double to, double max_yaw) {
  const double delta = wrapAngle(to - from);
  if (std::abs(delta) <= kYawTolerance) return;
  // Leading with the foot on the turning side opens the stance instead of crossing the feet.
  sequence.setFirstFoot(delta > 0.0 ? FootSide::Left : FootSide::Right);
  const int turns = static_cast<int>(std::ceil(std::abs(delta) / max_yaw - 1e-9));
  for (int k = 1; k <= turns; ++k) sequence.placeStance({position.x(), position.y(), from + delta * k / turns});
}

// Walks straight from `from` to `to` keeping heading `yaw` (forward or backward); each landing
// foot ends at most max_length ahead of the standing foot along the walking direction.
void walkStraight(StepSequence& sequence, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double yaw,
                  double max_length, double width) {
  const double distance = (to - from).norm();
  if (distance <= kPositionTolerance) return;
  const Eigen::Vector2d direction = (to - from) / distance;
  const int strides = static_cast<int>(std::ceil(distance / max_length - 1e-9));
  const double advance = distance / strides;
  for (int k = 1; k <= strides; ++k) {
    const Eigen::Vector2d point = from + direction * (advance * k);
    const FootSide side = sequence.nextFoot();
    sequence.step(side, soleInStance({point.x(), point.y(), yaw}, side, width));
  }
  const FootSide last = sequence.nextFoot();
  sequence.step(last, soleInStance({to.x(), to.y(), yaw}, last, width));
}

}  // namespace

GroundPose stanceOf(const GroundPose& left_sole, const GroundPose& right_sole) {
  return {(left_sole.x + right_sole.x) / 2.0, (left_sole.y + right_sole.y) / 2.0,
          wrapAngle(left_sole.yaw + wrapAngle(right_sole.yaw - left_sole.yaw) / 2.0)};
}

GroundPose soleInStance(const GroundPose& stance, FootSide side, double step_width) {
  const double lateral = (side == FootSide::Left ? 0.5 : -0.5) * step_width;
  return {stance.x - std::sin(stance.yaw) * lateral, stance.y + std::cos(stance.yaw) * lateral, stance.yaw};
}

std::vector<PlannedStep> planTurnWalkTurn(const GroundPose& left_sole, const GroundPose& right_sole,
                                          const GroundPose& goal_stance, const WalkingLimits& limits) {
  const double max_yaw = degreesToRadians(limits.max_step_yaw_deg);
  const double width = limits.nominal_step_width;
  StepSequence sequence(left_sole, right_sole, width);
  const GroundPose start = stanceOf(left_sole, right_sole);
  const Eigen::Vector2d from = positionOf(start);
  const Eigen::Vector2d to = positionOf(goal_stance);

  double heading = start.yaw;
  if ((to - from).norm() > kPositionTolerance) {
    // Face along the line of travel, forward or backward, whichever turns less overall.
    const double forward = std::atan2(to.y() - from.y(), to.x() - from.x());
    const double backward = wrapAngle(forward + M_PI);
    auto turning = [&](double walk_yaw) {
      return std::abs(wrapAngle(walk_yaw - start.yaw)) + std::abs(wrapAngle(goal_stance.yaw - walk_yaw));
    };
    heading = turning(forward) <= turning(backward) ? forward : backward;
    turnInPlace(sequence, from, start.yaw, heading, max_yaw);
    walkStraight(sequence, from, to, heading, std::min(limits.planned_step_length, limits.max_step_length), width);
  }
  turnInPlace(sequence, to, heading, goal_stance.yaw, max_yaw);
  if (!sequence.squaredAt(goal_stance)) sequence.placeStance(goal_stance);
  return sequence.steps_;
}

}  // namespace behavior_nodes_plugins
