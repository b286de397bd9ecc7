// The humanoid URDF in Bullet: structure, placement, standing under joint hold.
#include "bullet_sim/robot_config.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

using namespace bullet_sim;
using test::stepFor;

namespace {
RobotConfig robot() { return loadRobotConfig(test::configPath("robots/humanoid.yaml")); }

double soleHeight(const PhysicsWorld& sim, const std::string& frame) {
  Eigen::Isometry3d pose;
  EXPECT_TRUE(sim.framePose(frame, pose));
  return pose.translation().z();
}
}  // namespace

TEST(RobotModel, HumanoidHasTheIssuesJointsAndMass) {
  const RobotConfig config = robot();
  PhysicsWorld sim(WorldDescription{}, config);
  ASSERT_TRUE(sim.hasRobot());
  EXPECT_EQ(sim.jointNames().size(), 29u + 2u + 12u);  // body, neck, two 6-DOF hands
  for (const char* frame : {"head_camera_left_optical_frame", "head_camera_right_optical_frame", "left_palm_frame"}) {
    Eigen::Isometry3d pose;
    EXPECT_TRUE(sim.framePose(frame, pose)) << frame;
  }
  Eigen::Isometry3d left, right, head;
  sim.framePose("head_camera_left_link", left);
  sim.framePose("head_camera_right_link", right);
  EXPECT_NEAR((left.translation() - right.translation()).norm(), 0.05, 1e-9);  // stereo baseline
  sim.framePose("head", head);
  EXPECT_GT(head.translation().z(), 1.4);
  EXPECT_LT(head.translation().z(), 1.75);
}

TEST(RobotModel, StartsWithSolesOnTheFloorAtTheWorldStartPose) {
  WorldDescription world;
  world.robot_start.translation() = Eigen::Vector3d(1.0, -2.0, 0.0);
  PhysicsWorld sim(world, robot());
  EXPECT_NEAR(soleHeight(sim, "left_sole_frame"), 0.001, 1e-6);
  EXPECT_NEAR(soleHeight(sim, "right_sole_frame"), 0.001, 1e-6);
  EXPECT_NEAR(sim.basePose().translation().x(), 1.0, 0.05);
  EXPECT_NEAR(sim.basePose().translation().y(), -2.0, 1e-6);
}

TEST(RobotModel, StandsUnderJointHold) {
  const RobotConfig config = robot();
  PhysicsWorld sim(WorldDescription{}, config);
  ASSERT_EQ(test::holdHome(sim, config), "");
  const double z0 = sim.basePose().translation().z();
  stepFor(sim, 3.0);
  EXPECT_NEAR(sim.basePose().translation().z(), z0, 0.03);
  EXPECT_GT(sim.basePose().linear()(2, 2), 0.98);  // pelvis upright
  std::vector<double> q, qd;
  sim.jointState(q, qd);
  for (size_t i = 0; i < q.size(); ++i)
    EXPECT_NEAR(q[i], config.holdTarget(sim.jointNames()[i]).position, 0.05) << sim.jointNames()[i];
}

TEST(RobotModel, LimpRobotFallsAndPelvisSupportHoldsItUpAndReportsItsWrench) {
  const RobotConfig config = robot();
  {
    PhysicsWorld sim(WorldDescription{}, config);
    const double z0 = sim.basePose().translation().z();
    stepFor(sim, 1.5);
    EXPECT_LT(sim.basePose().translation().z(), z0 - 0.2);  // no hidden help
    EXPECT_EQ(sim.pelvisSupportWrench().first.norm(), 0.0);
  }
  PhysicsWorld sim(WorldDescription{}, config);
  PelvisSupport support;
  support.enabled = true;
  sim.setPelvisSupport(support);
  const double z0 = sim.basePose().translation().z();
  stepFor(sim, 1.5);
  EXPECT_NEAR(sim.basePose().translation().z(), z0, 0.1);
  EXPECT_GT(sim.pelvisSupportWrench().first.z(), 300.0);  // carries most of the limp robot's weight
}

TEST(RobotModel, WrenchOnTheRobotPushesIt) {
  const RobotConfig config = robot();
  PhysicsWorld sim(WorldDescription{}, config);
  PelvisSupport support;
  support.enabled = true;
  sim.setPelvisSupport(support);
  stepFor(sim, 0.5);
  const double y0 = sim.basePose().translation().y();
  std::string error;
  ASSERT_TRUE(sim.applyWrench("robot/chest", {0, 300.0, 0}, {}, {}, true, 0.5, &error)) << error;
  stepFor(sim, 0.5);
  EXPECT_GT(sim.basePose().translation().y(), y0 + 0.02);
  EXPECT_FALSE(sim.applyWrench("robot/no_link", {0, 1, 0}, {}, {}, true, 0.5, &error));
}
