// StanceCorrection: which foot steps after a plan, where it aims, and when the correction ends.
#include <gtest/gtest.h>

#include "humanoid_wbc/stance_correction.h"

namespace humanoid_wbc {
namespace {

Eigen::Isometry3d sole(double x, double y, double yaw_deg = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << x, y, 0.0;
  pose.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

double yawDegOf(const Eigen::Isometry3d& pose) {
  return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) * 180.0 / M_PI;
}

StanceCorrectionParameters parameters(int max_steps) {
  StanceCorrectionParameters p;
  p.max_steps = max_steps;
  return p;
}

const std::array<std::optional<Eigen::Isometry3d>, 2> kTargets = {sole(2.0, 0.09), sole(2.0, -0.09)};

// The next step, walked.
std::optional<PlannedFootstep> take(StanceCorrection& correction, const std::array<Eigen::Isometry3d, 2>& feet) {
  const std::optional<PlannedFootstep> step = correction.next(feet);
  if (step) correction.accept(*step);
  return step;
}

TEST(StanceCorrection, FeetWithinToleranceTakeNoStep) {
  StanceCorrection correction(parameters(4));
  correction.start("walk", kTargets);
  EXPECT_TRUE(correction.active());
  EXPECT_FALSE(correction.next({sole(2.005, 0.09, 1.0), sole(1.996, -0.092)}).has_value());
}

TEST(StanceCorrectionOff, ZeroStepsNeverStarts) {
  StanceCorrection correction(parameters(0));
  correction.start("walk", kTargets);
  EXPECT_FALSE(correction.active());
  EXPECT_FALSE(correction.next({sole(1.8, 0.09), sole(1.8, -0.09)}).has_value());
}

TEST(StanceCorrection, TheFootFurthestOutStepsToItsTarget) {
  StanceCorrection correction(parameters(4));
  correction.start("walk", kTargets);
  // Left 3 cm short, right 12 cm short and 4 deg off.
  const auto step = correction.next({sole(1.97, 0.09), sole(1.88, -0.09, 4.0)});
  ASSERT_TRUE(step.has_value());
  EXPECT_EQ(step->side, FootSide::Right);
  EXPECT_EQ(step->command_id, "walk");
  EXPECT_TRUE(step->sole_pose.isApprox(*kTargets[1], 1e-12));
}

TEST(StanceCorrection, AProposedStepIsNotCountedUntilAccepted) {
  StanceCorrection correction(parameters(1));
  correction.start("walk", kTargets);
  const std::array<Eigen::Isometry3d, 2> feet = {sole(1.95, 0.12), sole(1.85, -0.05)};
  const auto worst = correction.next(feet);
  ASSERT_TRUE(worst.has_value());
  EXPECT_EQ(worst->side, FootSide::Right);
  // Refused (say, too close to the other foot): the other foot instead, still the first step.
  const auto other = correction.next(feet, static_cast<int>(worst->side));
  ASSERT_TRUE(other.has_value());
  EXPECT_EQ(other->side, FootSide::Left);
  correction.accept(*other);
  EXPECT_FALSE(correction.next(feet).has_value());  // the one step allowed is spent
}

TEST(StanceCorrection, YawAloneOutOfToleranceCorrects) {
  StanceCorrection correction(parameters(4));
  correction.start("turn", kTargets);
  const auto step = correction.next({sole(2.0, 0.09, -2.5), sole(2.0, -0.09)});
  ASSERT_TRUE(step.has_value());
  EXPECT_EQ(step->side, FootSide::Left);
  EXPECT_NEAR(yawDegOf(step->sole_pose), 0.0, 1e-9);
}

TEST(StanceCorrection, ASecondCorrectionAimsPastByWhatTheFirstMissed) {
  StanceCorrection correction(parameters(4));
  correction.start("walk", kTargets);
  ASSERT_TRUE(take(correction, {sole(2.0, 0.09), sole(1.9, -0.09)}).has_value());
  // The right foot landed 1.7 cm inward (toward +y) and 1 cm short, 2 deg turned left.
  const auto second = correction.next({sole(2.0, 0.09), sole(1.99, -0.073, 2.0)});
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->side, FootSide::Right);
  EXPECT_NEAR(second->sole_pose.translation().x(), 2.01, 1e-9);
  EXPECT_NEAR(second->sole_pose.translation().y(), -0.107, 1e-9);
  EXPECT_NEAR(yawDegOf(second->sole_pose), -2.0, 1e-9);
}

TEST(StanceCorrection, TheAimOffsetIsBounded) {
  StanceCorrectionParameters p = parameters(4);
  p.max_aim_offset = 0.02;
  StanceCorrection correction(p);
  correction.start("walk", kTargets);
  ASSERT_TRUE(take(correction, {sole(1.8, 0.09), sole(2.0, -0.09)}).has_value());
  // Missed by 10 cm: the next aim goes only 2 cm past.
  const auto second = correction.next({sole(1.9, 0.09), sole(2.0, -0.09)});
  ASSERT_TRUE(second.has_value());
  EXPECT_NEAR(second->sole_pose.translation().x(), 2.02, 1e-9);
}

TEST(StanceCorrection, EndsWhenTheStepsAreSpent) {
  StanceCorrection correction(parameters(2));
  correction.start("walk", kTargets);
  const std::array<Eigen::Isometry3d, 2> off = {sole(1.9, 0.09), sole(1.9, -0.09)};
  ASSERT_TRUE(take(correction, off).has_value());
  ASSERT_TRUE(take(correction, off).has_value());
  EXPECT_FALSE(correction.next(off).has_value());
  EXPECT_NEAR(worstSoleError(kTargets, off).position, 0.1, 1e-9);
}

TEST(StanceCorrection, ASideThePlanDidNotMoveIsLeftWhereItIs) {
  StanceCorrection correction(parameters(4));
  const std::array<std::optional<Eigen::Isometry3d>, 2> targets = {sole(0.2, 0.09), std::nullopt};
  correction.start("one step", targets);
  const std::array<Eigen::Isometry3d, 2> feet = {sole(0.195, 0.09), sole(-0.3, -0.2, 20.0)};
  EXPECT_FALSE(correction.next(feet).has_value());
  EXPECT_NEAR(worstSoleError(targets, feet).position, 0.005, 1e-9);
}

TEST(SoleError, MeasuresOnTheFloor) {
  Eigen::Isometry3d lifted = sole(1.03, 0.04, -7.0);
  lifted.translation().z() = 0.2;
  const SoleError error = soleError(sole(1.0, 0.0, 3.0), lifted);
  EXPECT_NEAR(error.position, 0.05, 1e-9);
  EXPECT_NEAR(error.yaw_deg, 10.0, 1e-9);
}

}  // namespace
}  // namespace humanoid_wbc
