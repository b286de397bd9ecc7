// Rigid objects and scenario operations with real Bullet physics, no robot.
#include "test_helpers.h"

#include <gtest/gtest.h>

using namespace bullet_sim;
using test::state;
using test::stepFor;
using test::stepUntil;

TEST(Objects, BallsDroppedOnTheTableComeToRestOnIt) {
  PhysicsWorld sim(test::world("table_balls"), RobotConfig{});
  const double top = 0.75, radius = 0.033;
  for (int i = 1; i <= 6; ++i) {
    const std::string name = "ball_" + std::to_string(i);
    EXPECT_TRUE(stepUntil(sim, 6.0,
                          [&] {
                            const ObjectState s = state(sim, name);
                            return s.linear_velocity.norm() < 0.005 &&
                                   std::abs(s.pose.translation().z() - (top + radius)) < 0.003;
                          }))
        << name << " z=" << state(sim, name).pose.translation().z();
  }
  // And stays: a second later it is in the same place.
  const Eigen::Vector3d before = state(sim, "ball_1").pose.translation();
  stepFor(sim, 1.0);
  EXPECT_LT((state(sim, "ball_1").pose.translation() - before).norm(), 0.01);
}

TEST(Objects, ImpulseMovesABallAndStaticTablesRefuseForces) {
  PhysicsWorld sim(test::world("table_balls"), RobotConfig{});
  stepFor(sim, 2.0);
  const Eigen::Vector3d before = state(sim, "ball_2").pose.translation();
  std::string error;
  ASSERT_TRUE(sim.applyImpulse("ball_2", {0.0, 0.0, 0.15}, {}, true, &error)) << error;  // ~2.6 m/s up
  stepFor(sim, 0.1);
  EXPECT_GT(state(sim, "ball_2").pose.translation().z(), before.z() + 0.1);
  EXPECT_FALSE(sim.applyWrench("table", {10, 0, 0}, {}, {}, true, 1.0, &error));
  EXPECT_FALSE(sim.applyWrench("nothing", {10, 0, 0}, {}, {}, true, 1.0, &error));
}

TEST(Objects, WrenchPushesForItsDurationOnly) {
  WorldDescription world;
  world.objects.push_back(parseObjectYaml("{name: crate, type: box, mass: 2.0, pose: {z: 0.15}, friction: 0.0}"));
  PhysicsWorld sim(world, RobotConfig{});
  stepFor(sim, 0.2);
  std::string error;
  ASSERT_TRUE(sim.applyWrench("crate", {4.0, 0, 0}, {}, {}, true, 0.5, &error)) << error;
  stepFor(sim, 0.5);
  const double v_end = state(sim, "crate").linear_velocity.x();
  EXPECT_NEAR(v_end, 4.0 * 0.5 / 2.0, 0.05);  // frictionless: a = F / m
  stepFor(sim, 0.5);
  EXPECT_NEAR(state(sim, "crate").linear_velocity.x(), v_end, 0.05);  // no force after the duration
}

TEST(Objects, SetPoseAddAndRemove) {
  PhysicsWorld sim(test::world("table_balls"), RobotConfig{});
  std::string error;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(2.0, 1.0, 0.033);
  ASSERT_TRUE(sim.setObjectPose("ball_3", pose, &error)) << error;
  stepFor(sim, 0.5);
  EXPECT_LT((state(sim, "ball_3").pose.translation() - pose.translation()).norm(), 0.01);

  ASSERT_TRUE(sim.addObject(parseObjectYaml("{name: blocker, type: person, pose: {x: 2.0, y: -1.0}}"), &error))
      << error;
  EXPECT_FALSE(sim.addObject(parseObjectYaml("{name: blocker, type: ball}"), &error));
  ASSERT_TRUE(sim.addObject(parseObjectYaml("{name: ball_7, type: ball, pose: {x: 2.0, y: -1.0, z: 2.5}}"), &error));
  // The person is solid: a ball dropped on its head rests on top (1.75 m).
  stepFor(sim, 2.0);
  EXPECT_GT(state(sim, "ball_7").pose.translation().z(), 1.7);
  ASSERT_TRUE(sim.removeObject("blocker", &error));
  EXPECT_TRUE(stepUntil(sim, 2.0, [&] { return state(sim, "ball_7").pose.translation().z() < 0.05; }));
  EXPECT_FALSE(sim.removeObject("blocker", &error));
  ObjectState unused;
  EXPECT_FALSE(sim.objectState("blocker", unused));
}

TEST(Objects, SameSeedSameWorldSameMotion) {
  auto run = [](uint32_t seed) {
    PhysicsWorld sim(test::world("table_balls", seed), RobotConfig{});
    stepFor(sim, 1.0);
    std::vector<Eigen::Vector3d> positions;
    for (const auto& s : sim.objectStates()) positions.push_back(s.pose.translation());
    return positions;
  };
  const auto a = run(11), b = run(11), c = run(12);
  ASSERT_EQ(a.size(), b.size());
  double differ = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i], b[i]) << i;  // bitwise: Bullet is deterministic for the same inputs
    differ += (a[i] - c[i]).norm();
  }
  EXPECT_GT(differ, 0.01);
}
