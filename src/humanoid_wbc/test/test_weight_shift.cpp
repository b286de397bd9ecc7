// WeightShift: how long the weight takes to move over the standing foot, where it moves the CoM
// reference and the weight share, and what a leg put back down does.
#include <gtest/gtest.h>

#include "humanoid_wbc/weight_shift.h"

namespace humanoid_wbc {
namespace {

constexpr double kDt = 0.002;

TEST(WeightShift, TakesItsShiftTimeBeforeALegMayMove) {
  WeightShift shift(kDt, 1.0);
  EXPECT_EQ(shift.standingSide(), -1);
  EXPECT_DOUBLE_EQ(shift.timeLeft(), 1.0);
  int ticks = 0;
  while (!shift.done() && ticks < 10000) {
    shift.update(0, false);  // the left leg lifts: the right foot stands
    ++ticks;
  }
  EXPECT_NEAR(ticks * kDt, 1.0, 2 * kDt);
  EXPECT_EQ(shift.standingSide(), 1);
  EXPECT_NEAR(shift.timeLeft(), 0.0, 1e-9);
}

TEST(WeightShift, MovesTheComOverTheStandingSoleAndTheWeightOntoIt) {
  WeightShift shift(kDt, 0.5);
  const Eigen::Vector3d right_sole(0.0, -0.09, 0.0);
  for (int i = 0; i < 125; ++i) shift.update(0, false);  // half way in time
  Eigen::Vector3d com(0.0, 0.0, 0.9);
  double left_share = 0.5;
  shift.apply(right_sole, &com, &left_share);
  EXPECT_NEAR(com.y(), -0.045, 1e-3);  // minimum jerk is half way at half the time
  EXPECT_DOUBLE_EQ(com.z(), 0.9);      // only x-y move
  EXPECT_NEAR(left_share, 0.25, 1e-3);
  for (int i = 0; i < 200; ++i) shift.update(0, false);
  com = Eigen::Vector3d(0.0, 0.0, 0.9);
  left_share = 0.5;
  shift.apply(right_sole, &com, &left_share);
  EXPECT_NEAR(com.y(), -0.09, 1e-9);
  EXPECT_NEAR(left_share, 0.0, 1e-9);
}

TEST(WeightShift, WalkingOrNoLegShiftsTheWeightBack) {
  WeightShift shift(kDt, 0.2);
  for (int i = 0; i < 100; ++i) shift.update(1, false);
  ASSERT_TRUE(shift.done());
  EXPECT_EQ(shift.standingSide(), 0);
  for (int i = 0; i < 50; ++i) shift.update(1, true);  // walking: no weight shift for legs
  EXPECT_FALSE(shift.done());
  for (int i = 0; i < 100; ++i) shift.update(-1, false);
  EXPECT_EQ(shift.standingSide(), -1);
}

TEST(WeightShift, ALegPutDownIsReportedOnceAndTheShiftStartsOver) {
  WeightShift shift(kDt, 0.2);
  for (int i = 0; i < 100; ++i) shift.update(0, false);
  EXPECT_FALSE(shift.released(0, true));  // lifted
  EXPECT_FALSE(shift.released(0, true));
  EXPECT_TRUE(shift.released(0, false));  // back on the floor
  EXPECT_FALSE(shift.released(0, false));
  EXPECT_FALSE(shift.released(1, false));  // the other leg never lifted
  shift.restart();
  EXPECT_FALSE(shift.done());
  EXPECT_EQ(shift.standingSide(), -1);
}

}  // namespace
}  // namespace humanoid_wbc
