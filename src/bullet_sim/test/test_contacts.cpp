// What touches what: the per-pair contact report (PhysicsWorld::contacts) with real Bullet physics.
#include "bullet_sim/robot_config.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace bullet_sim;
using test::stepFor;

namespace {
const BodyContact* find(const std::vector<BodyContact>& contacts, const std::string& a, const std::string& b) {
  for (const auto& c : contacts)
    if ((c.body_a == a && c.body_b == b) || (c.body_a == b && c.body_b == a)) return &c;
  return nullptr;
}
}  // namespace

TEST(Contacts, ACrateOnTheFloorReportsItsWeightAtTheFloor) {
  WorldDescription world;
  world.objects.push_back(parseObjectYaml("{name: crate, type: box, mass: 2.0, pose: {z: 0.15}}"));
  PhysicsWorld sim(world, RobotConfig{});
  stepFor(sim, 1.0);
  const auto contacts = sim.contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].body_a, "crate");  // names sorted within the pair
  EXPECT_EQ(contacts[0].body_b, "floor");
  EXPECT_NEAR(contacts[0].normal_force, 2.0 * 9.81, 0.5);
  EXPECT_GE(contacts[0].points, 3);
  EXPECT_NEAR(contacts[0].point.z(), 0.0, 0.005);
  EXPECT_NEAR(contacts[0].point.head<2>().norm(), 0.0, 0.02);  // force-weighted: under the center
}

TEST(Contacts, BodiesApartAreNotReported) {
  WorldDescription world;
  world.objects.push_back(parseObjectYaml("{name: left, type: box, mass: 1.0, pose: {y: -0.5, z: 0.15}}"));
  world.objects.push_back(parseObjectYaml("{name: right, type: box, mass: 1.0, pose: {y: 0.5, z: 0.15}}"));
  PhysicsWorld sim(world, RobotConfig{});
  stepFor(sim, 0.5);
  const auto contacts = sim.contacts();
  EXPECT_EQ(contacts.size(), 2u);
  EXPECT_TRUE(find(contacts, "left", "floor"));
  EXPECT_TRUE(find(contacts, "right", "floor"));
  EXPECT_FALSE(find(contacts, "left", "right"));
}

TEST(Contacts, ACratePushedIntoAClosedPullDoorPressesThePanel) {
  WorldDescription world = test::world("door_right_pull");
  world.objects.push_back(parseObjectYaml(
      "{name: crate, type: box, size: {x: 0.2, y: 0.2, z: 0.2}, mass: 5.0, friction: 0.0, pose: {x: -0.4, z: 0.1}}"));
  PhysicsWorld sim(world, RobotConfig{});
  std::string error;
  ASSERT_TRUE(sim.applyWrench("crate", {60.0, 0, 0}, {}, {}, true, 3.0, &error)) << error;
  stepFor(sim, 2.0);
  const auto contacts = sim.contacts();
  const BodyContact* panel = find(contacts, "crate", "door/panel");
  ASSERT_TRUE(panel);
  EXPECT_NEAR(panel->normal_force, 60.0, 6.0);  // the latched panel holds the push
  EXPECT_LT(panel->point.x(), 0.0);             // on the approach face
  EXPECT_FALSE(find(contacts, "crate", "door/frame"));
}

TEST(Contacts, AStandingRobotStandsOnItsFeetAndNamesItsLinks) {
  const RobotConfig config = loadRobotConfig(test::configPath("robots/humanoid.yaml"));
  PhysicsWorld sim(WorldDescription{}, config);
  ASSERT_EQ(test::holdHome(sim, config), "");
  stepFor(sim, 1.0);
  const auto contacts = sim.contacts();
  ASSERT_EQ(contacts.size(), 2u);
  for (const char* foot : {"robot/left_foot", "robot/right_foot"}) {
    const BodyContact* c = find(contacts, foot, "floor");
    ASSERT_TRUE(c) << foot;
    EXPECT_GT(c->normal_force, 100.0) << foot;
  }
}
