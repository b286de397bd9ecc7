// The door mechanism with real Bullet physics, no robot: latch, lever, closer, door stop.
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace bullet_sim;
using test::joint;
using test::state;
using test::stepFor;
using test::stepUntil;

namespace {
// A force on the panel near its latch edge, 1 m up; +1 pulls a pull door / pushes a push door open.
void forceOnPanel(PhysicsWorld& sim, bool hinge_right, bool push, double newtons, double seconds) {
  const double latch_y = hinge_right ? 0.3 : -0.3;
  const double open_x = push ? 1.0 : -1.0;
  std::string error;
  ASSERT_TRUE(
      sim.applyWrench("door/panel", {open_x * newtons, 0, 0}, {0, 0, 0}, {0.0, latch_y, 1.0}, false, seconds, &error))
      << error;
}

// Turns the lever down with a torque about its axis (the panel normal, signed by hinge side).
void turnLever(PhysicsWorld& sim, bool hinge_right, double newton_meters, double seconds) {
  std::string error;
  ASSERT_TRUE(sim.applyWrench("door/lever", {0, 0, 0}, {hinge_right ? newton_meters : -newton_meters, 0, 0}, {}, true,
                              seconds, &error))
      << error;
}

struct DoorCase {
  const char* world;
  bool hinge_right, push;
};
}  // namespace

class DoorWorlds : public ::testing::TestWithParam<DoorCase> {};

TEST_P(DoorWorlds, LatchedUntilLeverPassesReleaseThenOpensAndCloserShutsIt) {
  const DoorCase c = GetParam();
  PhysicsWorld sim(test::world(c.world), RobotConfig{});
  stepFor(sim, 0.2);
  EXPECT_TRUE(state(sim, "door").latched);

  // 60 N at the latch edge: the latch holds.
  forceOnPanel(sim, c.hinge_right, c.push, 60.0, 1.0);
  stepFor(sim, 1.0);
  EXPECT_LT(joint(state(sim, "door"), "hinge"), 0.006);
  EXPECT_TRUE(state(sim, "door").latched);

  // A lever turned, but short of the release angle, still latches (torque 0.3 + 0.6 * 0.4 < 0.58).
  turnLever(sim, c.hinge_right, 0.58, 1.0);
  forceOnPanel(sim, c.hinge_right, c.push, 60.0, 1.0);
  stepFor(sim, 1.0);
  const double partial = joint(state(sim, "door"), "lever");
  EXPECT_GT(partial, 0.2);
  EXPECT_LT(partial, 35.0 * M_PI / 180.0);
  EXPECT_LT(joint(state(sim, "door"), "hinge"), 0.006);

  // Lever fully turned, then the same force: the panel swings open.
  turnLever(sim, c.hinge_right, 3.0, 1.5);
  stepFor(sim, 0.3);
  EXPECT_GT(joint(state(sim, "door"), "lever"), 35.0 * M_PI / 180.0);
  EXPECT_FALSE(state(sim, "door").latched);
  forceOnPanel(sim, c.hinge_right, c.push, 60.0, 1.2);
  EXPECT_TRUE(stepUntil(sim, 1.2, [&] { return joint(state(sim, "door"), "hinge") > 0.5; }));

  // Released: the closer pulls it shut and the latch catches.
  EXPECT_TRUE(stepUntil(sim, 10.0, [&] {
    const ObjectState s = state(sim, "door");
    return s.latched && joint(s, "hinge") < 0.01;
  }));
  EXPECT_LT(joint(state(sim, "door"), "lever"), 0.05);
}

TEST_P(DoorWorlds, DoorStopHoldsAgainstTheWrongDirection) {
  const DoorCase c = GetParam();
  PhysicsWorld sim(test::world(c.world), RobotConfig{});
  turnLever(sim, c.hinge_right, 3.0, 2.0);
  stepFor(sim, 0.3);
  forceOnPanel(sim, c.hinge_right, c.push, -80.0, 1.0);
  stepFor(sim, 1.0);
  EXPECT_GT(joint(state(sim, "door"), "hinge"), -0.01);
}

INSTANTIATE_TEST_SUITE_P(AllDoors, DoorWorlds,
                         ::testing::Values(DoorCase{"door_right_pull", true, false},
                                           DoorCase{"door_right_push", true, true},
                                           DoorCase{"door_left_pull", false, false},
                                           DoorCase{"door_left_push", false, true}));

TEST(Door, NoCloserDoorStaysWhereLeft) {
  PhysicsWorld sim(test::world("break_room_left_pull"), RobotConfig{});
  std::string error;
  ASSERT_TRUE(sim.setDoorAngles("door", 0.7, 0.0, &error)) << error;
  stepFor(sim, 3.0);
  EXPECT_NEAR(joint(state(sim, "door"), "hinge"), 0.7, 0.01);
  EXPECT_FALSE(state(sim, "door").latched);
}

TEST(Door, CloserShutsAnOpenDoor) {
  PhysicsWorld sim(test::world("door_right_pull"), RobotConfig{});
  std::string error;
  ASSERT_TRUE(sim.setDoorAngles("door", 1.0, 0.0, &error)) << error;
  stepFor(sim, 0.5);
  const double after_half_second = joint(state(sim, "door"), "hinge");
  EXPECT_LT(after_half_second, 0.99);
  EXPECT_GT(after_half_second, 0.3);  // damped, not slammed
  EXPECT_TRUE(stepUntil(sim, 10.0, [&] { return state(sim, "door").latched; }));
}

TEST(Door, StiffLeverNeedsMoreTorque) {
  // break_room: lever preload 0.8 + 1.5 * q; 1 N m stops short of the 40 deg release.
  PhysicsWorld sim(test::world("break_room_left_pull"), RobotConfig{});
  turnLever(sim, false, 1.0, 1.5);
  stepFor(sim, 1.5);
  EXPECT_LT(joint(state(sim, "door"), "lever"), 40.0 * M_PI / 180.0);
  EXPECT_TRUE(state(sim, "door").latched);
}

namespace {
WorldDescription withHandle(const char* world_name, const char* handle, double release_deg) {
  WorldDescription world = test::world(world_name);
  world.objects[0].texts["handle"] = handle;
  world.objects[0].numbers["lever.release_deg"] = release_deg;
  return world;
}
}  // namespace

TEST(Door, KnobDoorOpensOnlyWhenTheKnobIsTurned) {
  PhysicsWorld sim(withHandle("door_right_pull", "knob", 35.0), RobotConfig{});
  const auto classes = sim.instances();
  EXPECT_TRUE(
      std::any_of(classes.begin(), classes.end(), [](const InstanceInfo& i) { return i.class_name == "door_knob"; }));
  forceOnPanel(sim, true, false, 60.0, 1.0);
  stepFor(sim, 1.0);
  EXPECT_LT(joint(state(sim, "door"), "hinge"), 0.006);
  turnLever(sim, true, 3.0, 1.5);
  stepFor(sim, 0.3);
  forceOnPanel(sim, true, false, 60.0, 1.0);
  EXPECT_TRUE(stepUntil(sim, 1.2, [&] { return joint(state(sim, "door"), "hinge") > 0.3; }));
}

TEST(Door, PushBarReleasesWhenPressedAndIsOnlyForPushDoors) {
  PhysicsWorld sim(withHandle("door_left_push", "push_bar", 8.0), RobotConfig{});
  std::string error;
  // Pushing the panel (not the bar) does nothing: latched.
  forceOnPanel(sim, false, true, 60.0, 1.0);
  stepFor(sim, 1.0);
  EXPECT_LT(joint(state(sim, "door"), "hinge"), 0.006);
  // Pressing the bar toward the panel releases the latch and the same push opens the door.
  ASSERT_TRUE(sim.applyWrench("door/lever", {40.0, 0, 0}, {}, {}, true, 1.5, &error)) << error;
  EXPECT_TRUE(stepUntil(sim, 0.5, [&] { return !state(sim, "door").latched; }));
  forceOnPanel(sim, false, true, 60.0, 1.0);
  EXPECT_TRUE(stepUntil(sim, 1.2, [&] { return joint(state(sim, "door"), "hinge") > 0.3; }));
  EXPECT_THROW(PhysicsWorld(withHandle("door_left_pull", "push_bar", 8.0), RobotConfig{}), std::runtime_error);
}
