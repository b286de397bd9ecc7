#include "test_helpers.h"

#include <gtest/gtest.h>

using namespace bullet_sim;
using bullet_sim::test::configPath;

TEST(WorldDescription, LoadsEveryWorldNamedInTheIssue) {
  for (const char* name : {"door_right_pull", "door_right_push", "door_left_pull", "door_left_push",
                           "break_room_left_pull", "table_balls", "two_tables", "table_bottle_door"}) {
    const WorldDescription world = test::world(name);
    EXPECT_EQ(world.name, name);
    EXPECT_FALSE(world.objects.empty()) << name;
  }
  const WorldDescription door = test::world("door_left_push");
  ASSERT_EQ(door.objects.size(), 1u);
  EXPECT_EQ(door.objects[0].text("hinge_side", ""), "left");
  EXPECT_EQ(door.objects[0].text("opens", ""), "push");
  EXPECT_DOUBLE_EQ(door.objects[0].number("closer.stiffness", -1), 6.0);
  EXPECT_DOUBLE_EQ(door.objects[0].number("lever.release_deg", -1), 35.0);
}

TEST(WorldDescription, SeedsReproduceAndDiffer) {
  const WorldDescription nominal = test::world("table_balls");
  const WorldDescription a = randomized(nominal, 42), b = randomized(nominal, 42), c = randomized(nominal, 43);
  EXPECT_TRUE(a.robot_start.isApprox(b.robot_start));
  EXPECT_FALSE(a.robot_start.isApprox(c.robot_start));
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_TRUE(a.objects[i].pose.isApprox(b.objects[i].pose)) << a.objects[i].name;
    EXPECT_EQ(a.objects[i].numbers, b.objects[i].numbers);
  }
  EXPECT_NE(a.objects[0].number("height", 0), c.objects[0].number("height", 0));
  // Draws stay inside the half ranges of the file.
  EXPECT_NEAR(a.objects[0].number("height", 0), 0.75, 0.04 + 1e-12);
  EXPECT_NEAR(a.robot_start.translation().x(), 0.0, 0.1 + 1e-12);
  // Seed 0 is the nominal world.
  EXPECT_TRUE(randomized(nominal, 0).robot_start.isApprox(nominal.robot_start));
}

TEST(WorldDescription, DoorRandomizationChangesWidthAndCloser) {
  const WorldDescription a = test::world("door_right_pull", 5);
  const ObjectDescription& door = a.objects[0];
  EXPECT_NE(door.number("width", 0), 0.91);
  EXPECT_NEAR(door.number("width", 0), 0.91, 0.05);
  EXPECT_NE(door.number("closer.stiffness", 0), 6.0);
}

TEST(WorldDescription, ParsesObjectEntriesAndRejectsBadOnes) {
  const ObjectDescription o =
      parseObjectYaml("{name: blocker, type: person, pose: {x: 0.5, yaw_deg: 90}, radius: 0.3}");
  EXPECT_EQ(o.name, "blocker");
  EXPECT_EQ(o.type, "person");
  EXPECT_NEAR(o.pose.translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(o.pose.linear()(1, 0), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(o.number("radius", 0), 0.3);
  EXPECT_THROW(parseObjectYaml("{type: ball}"), std::runtime_error);
  EXPECT_THROW(parseObjectYaml("{name: [1, 2"), std::runtime_error);
  EXPECT_THROW(loadWorldFile(configPath("worlds/no_such_world.yaml")), std::runtime_error);
}

TEST(WorldDescription, RandomizingAnUnknownParameterIsAnError) {
  WorldDescription world;
  world.objects.push_back(parseObjectYaml("{name: b, type: ball, randomize: {radius: 0.01}}"));
  EXPECT_THROW(randomized(world, 1), std::runtime_error);
}
