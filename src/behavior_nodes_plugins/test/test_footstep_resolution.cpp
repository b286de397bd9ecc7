// Authored footsteps and goal stances are resolved from the walk's parentFrame into the world.
#include <gtest/gtest.h>

#include <cmath>

#include "behavior_nodes_plugins/footstep_resolution.h"
#include "behavior_nodes_plugins/pose_math.h"

using namespace behavior_nodes_plugins;

TEST(FootstepResolution, RowsAreTransformedByTheParentFramesPose) {
  // The parent (a door frame, say) stands at (1, 2, 0.1), turned 90 deg left.
  const Eigen::Isometry3d parent = poseFromXyzRpyDeg(1.0, 2.0, 0.1, 0.0, 0.0, 90.0);
  FootstepRow left;
  left.side = "left";
  left.x = 0.5;
  left.y = 0.1;
  left.yawDeg = 10.0;
  FootstepRow right = left;
  right.side = "right";
  right.y = -0.1;
  right.z = 0.05;
  const auto steps = resolveFootsteps(parent, {left, right});
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].side, FootSide::Left);
  EXPECT_EQ(steps[1].side, FootSide::Right);
  // Parent x is world y, parent y is world -x.
  EXPECT_TRUE(steps[0].sole_in_world.translation().isApprox(Eigen::Vector3d(0.9, 2.5, 0.1), 1e-12));
  EXPECT_TRUE(steps[1].sole_in_world.translation().isApprox(Eigen::Vector3d(1.1, 2.5, 0.15), 1e-12));
  EXPECT_NEAR(headingOf(steps[0].sole_in_world), degreesToRadians(100.0), 1e-12);
}

TEST(FootstepResolution, AGoalStanceInATiltedFrameLandsLevelOnTheGround) {
  // A detected object frame pitched 20 deg and rolled 10 deg, yawed 45 deg.
  const Eigen::Isometry3d parent = poseFromXyzRpyDeg(2.0, 0.0, 0.8, 10.0, 20.0, 45.0);
  const GroundPose goal = resolveGoalStance(parent, -0.6, 0.0, 0.0);
  const Eigen::Vector3d expected = parent * Eigen::Vector3d(-0.6, 0.0, 0.0);
  EXPECT_NEAR(goal.x, expected.x(), 1e-12);
  EXPECT_NEAR(goal.y, expected.y(), 1e-12);
  EXPECT_NEAR(goal.yaw, headingOf(parent), 1e-12);
  EXPECT_NEAR(goal.yaw, degreesToRadians(45.0), 1e-12);  // pitch and roll do not turn the heading here
  const Eigen::Isometry3d world = groundPoseToWorld(goal, 0.02);
  EXPECT_NEAR(world.translation().z(), 0.02, 1e-12);
  EXPECT_TRUE(world.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));  // level
}

TEST(FootstepResolution, RollPitchYawAreFixedAxesInThatOrder) {
  const Eigen::Isometry3d pose = poseFromXyzRpyDeg(0, 0, 0, 90.0, 0.0, 90.0);
  // Roll 90 about x turns y to z; yaw 90 about z then turns x to y.
  EXPECT_TRUE((pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((pose.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}
