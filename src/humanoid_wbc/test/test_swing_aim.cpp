// SwingAim: the feet follow the plan, keep their offsets while they stand, and (aiming on) a swing
// foot aims at its plan from where the stance foot really is, blended in over the swing.
#include <gtest/gtest.h>

#include "humanoid_wbc/floor_pose.h"
#include "humanoid_wbc/swing_aim.h"

namespace humanoid_wbc {
namespace {

WalkingReference standing(double left_x, double right_x) {
  WalkingReference reference;
  reference.sole[0] = floorPose(Eigen::Vector3d(left_x, 0.1, 0.0), 0.0);
  reference.sole[1] = floorPose(Eigen::Vector3d(right_x, -0.1, 0.0), 0.0);
  return reference;
}

TEST(SoleOffset, BetweenAndAppliedGivesTheModelPoseBack) {
  const Eigen::Isometry3d plan = floorPose(Eigen::Vector3d(1.0, 0.2, 0.0), 0.3);
  const Eigen::Isometry3d model = floorPose(Eigen::Vector3d(1.02, 0.19, 0.0), 0.35);
  const Eigen::Isometry3d back = SoleOffset::between(plan, model).applyTo(plan);
  EXPECT_LT((back.translation() - model.translation()).norm(), 1e-12);
  EXPECT_NEAR(yawOf(back), 0.35, 1e-12);
  const SoleOffset half = SoleOffset::interpolated(SoleOffset{}, SoleOffset::between(plan, model), 0.5);
  EXPECT_NEAR(half.shift.x(), 0.01, 1e-12);
  EXPECT_NEAR(half.yaw, 0.025, 1e-12);
}

TEST(SwingAim, WithoutAimingTheFeetFollowThePlan) {
  SwingAim feet(false, 0.3);
  const WalkingReference reference = standing(0.0, 0.0);
  feet.initialize({reference.sole[0], reference.sole[1]});
  WalkingReference swing = standing(0.1, 0.0);
  swing.in_contact[0] = false;
  // The stance foot really stands 2 cm further back: no matter.
  const std::array<Eigen::Isometry3d, 2> measured = {reference.sole[0],
                                                     floorPose(Eigen::Vector3d(-0.02, -0.1, 0.0), 0.0)};
  feet.update(0.0, swing, measured);
  EXPECT_FALSE(feet.inContact(0));
  EXPECT_TRUE(feet.inContact(1));
  EXPECT_LT((feet.sole(0).translation() - swing.sole[0].translation()).norm(), 1e-12);
  EXPECT_LT(feet.comShift(0.5).norm(), 1e-12);
}

TEST(SwingAim, ASwingFootAimsFromTheRealStanceFootOverTheBlendTime) {
  SwingAim feet(true, 0.3);
  const WalkingReference reference = standing(0.0, 0.0);
  feet.initialize({reference.sole[0], reference.sole[1]});
  feet.update(0.0, reference, {reference.sole[0], reference.sole[1]});
  // The right (stance) foot really stands 2 cm behind where the model has it.
  const std::array<Eigen::Isometry3d, 2> measured = {reference.sole[0],
                                                     floorPose(Eigen::Vector3d(-0.02, -0.1, 0.0), 0.0)};
  WalkingReference swing = standing(0.2, 0.0);
  swing.in_contact[0] = false;
  feet.update(1.0, swing, measured);  // lift-off: the offset starts from the standing one (none)
  EXPECT_LT((feet.sole(0).translation() - swing.sole[0].translation()).norm(), 1e-12);
  feet.update(1.15, swing, measured);  // half the blend time: half way (minimum jerk)
  EXPECT_NEAR(feet.sole(0).translation().x(), 0.2 + 0.01, 1e-9);
  feet.update(1.4, swing, measured);
  // Seen from the model's stance foot as the plan is from the real one: 2 cm further forward.
  EXPECT_NEAR(feet.sole(0).translation().x(), 0.22, 1e-9);
  EXPECT_NEAR(feet.comShift(0.0).x(), 0.0, 1e-12);  // the right foot carries it all, no offset
  EXPECT_NEAR(feet.comShift(1.0).x(), 0.02, 1e-9);
  // Landed, it keeps its offset; cleared, the feet take the plan as it is.
  WalkingReference landed = standing(0.2, 0.0);
  feet.update(1.5, landed, measured);
  EXPECT_TRUE(feet.inContact(0));
  EXPECT_NEAR(feet.sole(0).translation().x(), 0.22, 1e-9);
  feet.clearOffsets();
  feet.update(1.6, landed, measured);
  EXPECT_NEAR(feet.sole(0).translation().x(), 0.2, 1e-12);
}

TEST(SwingAim, ALiftedFootIsNotInContactUntilThePlanSaysSoAgain) {
  SwingAim feet(false, 0.3);
  const WalkingReference reference = standing(0.0, 0.0);
  feet.initialize({reference.sole[0], reference.sole[1]});
  feet.liftOff(1);
  EXPECT_FALSE(feet.inContact(1));
  feet.update(0.0, reference, {reference.sole[0], reference.sole[1]});
  EXPECT_TRUE(feet.inContact(1));
}

}  // namespace
}  // namespace humanoid_wbc
