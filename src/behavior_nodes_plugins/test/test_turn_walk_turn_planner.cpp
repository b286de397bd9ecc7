// The turn-walk-turn footstep planner: reaches the goal stance squared up, alternating feet,
// within the step length and step yaw limits.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "behavior_nodes_plugins/pose_math.h"
#include "behavior_nodes_plugins/turn_walk_turn_planner.h"

using namespace behavior_nodes_plugins;

namespace {

// Strides of 0.2 m (at most 0.4), 0.2 m wide, 30 deg: the dry run's limits.
WalkingLimits limits() { return dryRunWalkingLimits(); }

GroundPose stance(double x, double y, double yaw_deg) { return {x, y, degreesToRadians(yaw_deg)}; }

// Plans from a squared stance and checks every step against the limits; returns the plan.
std::vector<PlannedStep> planAndCheck(const GroundPose& start, const GroundPose& goal,
                                      const WalkingLimits& l = limits()) {
  const double width = l.nominal_step_width;
  GroundPose feet[2] = {soleInStance(start, FootSide::Left, width), soleInStance(start, FootSide::Right, width)};
  const auto steps = planTurnWalkTurn(feet[0], feet[1], goal, l);
  std::ostringstream where;
  where << "goal " << goal.x << ", " << goal.y << ", " << radiansToDegrees(goal.yaw) << " deg";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PlannedStep& step = steps[i];
    if (i > 0) {
      EXPECT_NE(step.side, steps[i - 1].side) << where.str() << ": step " << i << " does not alternate";
    }
    const int moving = step.side == FootSide::Left ? 0 : 1;
    const GroundPose& standing = feet[1 - moving];
    // The landing foot in the standing foot's frame.
    const double dx = step.sole.x - standing.x, dy = step.sole.y - standing.y;
    const double forward = std::cos(standing.yaw) * dx + std::sin(standing.yaw) * dy;
    const double lateral = -std::sin(standing.yaw) * dx + std::cos(standing.yaw) * dy;
    EXPECT_LE(std::abs(forward), std::min(l.planned_step_length, l.max_step_length) + 1e-9)
        << where.str() << ": step " << i << " too long";
    EXPECT_LE(std::abs(wrapAngle(step.sole.yaw - standing.yaw)), degreesToRadians(l.max_step_yaw_deg) + 1e-9)
        << where.str() << ": step " << i << " turns too far from the standing foot";
    EXPECT_LE(std::abs(wrapAngle(step.sole.yaw - feet[moving].yaw)), degreesToRadians(l.max_step_yaw_deg) + 1e-9)
        << where.str() << ": step " << i << " turns the foot too far";
    // The feet never cross: the left foot stays on the left of the right foot.
    EXPECT_GT(step.side == FootSide::Left ? lateral : -lateral, 0.5 * width) << where.str() << ": step " << i;
    feet[moving] = step.sole;
  }
  // Squared up at the goal.
  for (FootSide side : {FootSide::Left, FootSide::Right}) {
    const GroundPose expected = soleInStance(goal, side, width);
    const GroundPose& actual = feet[side == FootSide::Left ? 0 : 1];
    EXPECT_NEAR(actual.x, expected.x, 1e-9) << where.str();
    EXPECT_NEAR(actual.y, expected.y, 1e-9) << where.str();
    EXPECT_NEAR(wrapAngle(actual.yaw - expected.yaw), 0.0, 1e-9) << where.str();
  }
  return steps;
}

}  // namespace

TEST(TurnWalkTurnPlanner, WalksStraightAheadInTheFewestStridesTheStepLengthAllows) {
  const auto steps = planAndCheck(stance(0, 0, 0), stance(2.0, 0, 0));
  EXPECT_EQ(steps.size(), 11u);  // 2.0 m / 0.2 m = 10 strides, then the trailing foot squares up
  EXPECT_EQ(steps.front().side, FootSide::Left);
  for (const auto& step : steps) EXPECT_NEAR(step.sole.yaw, 0.0, 1e-12);
}

TEST(TurnWalkTurnPlanner, TurnsInPlaceWithinTheYawLimitLeadingWithTheFootOnTheTurningSide) {
  const auto left_turn = planAndCheck(stance(1, 1, 10), stance(1, 1, 100));
  EXPECT_EQ(left_turn.size(), 6u);  // 90 deg in three 30 deg stance changes of two steps
  EXPECT_EQ(left_turn.front().side, FootSide::Left);
  const auto right_turn = planAndCheck(stance(1, 1, 10), stance(1, 1, -50));
  EXPECT_EQ(right_turn.size(), 4u);
  EXPECT_EQ(right_turn.front().side, FootSide::Right);
}

TEST(TurnWalkTurnPlanner, TurnsTowardTheGoalWalksAndTurnsToItsHeading) {
  // Goal 1 m to the left, facing back: turn +90, walk 1 m, turn +90 more.
  const auto steps = planAndCheck(stance(0, 0, 0), stance(0, 1.0, 180));
  ASSERT_FALSE(steps.empty());
  bool walked_facing_goal = false;
  for (const auto& step : steps) walked_facing_goal |= std::abs(wrapAngle(step.sole.yaw - M_PI / 2)) < 1e-9;
  EXPECT_TRUE(walked_facing_goal);
}

TEST(TurnWalkTurnPlanner, WalksBackwardWhenThatTurnsLess) {
  // A goal behind, keeping the heading: no turning at all.
  const auto steps = planAndCheck(stance(0, 0, 0), stance(-0.8, 0, 0));
  EXPECT_EQ(steps.size(), 5u);  // 0.8 m / 0.2 m strides and the squaring step
  for (const auto& step : steps) EXPECT_NEAR(step.sole.yaw, 0.0, 1e-12);
}

TEST(TurnWalkTurnPlanner, EveryGoalOnAGridIsReachedWithinTheLimits) {
  WalkingLimits tight = limits();
  tight.max_step_length = 0.25;
  tight.planned_step_length = 0.3;  // capped by the maximum
  tight.max_step_yaw_deg = 20.0;
  tight.nominal_step_width = 0.24;
  for (double x : {-1.5, -0.3, 0.0, 0.7, 2.2})
    for (double y : {-1.0, 0.0, 0.45})
      for (double yaw : {-170.0, -45.0, 0.0, 95.0, 180.0})
        planAndCheck(stance(0.2, -0.1, 30), stance(x, y, yaw), tight);
}

TEST(TurnWalkTurnPlanner, NoStepsWhenStandingSquaredAtTheGoalAndTwoWhenTheFeetAreOff) {
  EXPECT_TRUE(planAndCheck(stance(0.5, 0.5, 45), stance(0.5, 0.5, 45)).empty());
  // Feet too far apart at the goal: step both into the nominal width.
  const auto steps = planTurnWalkTurn({0, 0.2, 0}, {0, -0.2, 0}, stance(0, 0, 0), limits());
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_NEAR(steps[0].sole.y, steps[0].side == FootSide::Left ? 0.1 : -0.1, 1e-12);
  EXPECT_NEAR(steps[1].sole.y, steps[1].side == FootSide::Left ? 0.1 : -0.1, 1e-12);
}

TEST(TurnWalkTurnPlanner, TheStanceIsMidwayBetweenTheSoles) {
  const GroundPose mid = stanceOf({1.0, 0.1, degreesToRadians(170)}, {1.2, -0.1, degreesToRadians(-170)});
  EXPECT_NEAR(mid.x, 1.1, 1e-12);
  EXPECT_NEAR(mid.y, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(mid.yaw), M_PI, 1e-12);  // halfway across the wrap, not zero
}
