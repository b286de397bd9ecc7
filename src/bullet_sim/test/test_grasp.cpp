// Grasp constraints: a closing hand touching a small object holds it; forces stay bounded.
#include "bullet_sim/robot_config.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

using namespace bullet_sim;
using test::state;
using test::stepFor;
using test::stepUntil;

namespace {
class GraspTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = loadRobotConfig(test::configPath("robots/humanoid.yaml"));
    sim_ = std::make_unique<PhysicsWorld>(WorldDescription{}, config_);
    PelvisSupport support;
    support.enabled = true;
    sim_->setPelvisSupport(support);
    command({});
    // A 4 cm cube just touching the left palm (the palm faces -y of the hand, palm_frame is on it).
    Eigen::Isometry3d palm;
    ASSERT_TRUE(sim_->framePose("left_palm_frame", palm));
    // Turned 0.5 rad about the palm normal, so a grasp that snapped orientations would show.
    cube_pose_ = palm * Eigen::Translation3d(0.0, -0.0185, 0.0) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY());
    std::string error;
    ASSERT_TRUE(sim_->addObject(
        parseObjectYaml("{name: cube, type: box, mass: 0.1, size: {x: 0.04, y: 0.04, z: 0.04}}"), &error));
    ASSERT_TRUE(sim_->setObjectPose("cube", cube_pose_, &error)) << error;
  }

  // Holds every joint at home except the overrides.
  void command(const std::map<std::string, double>& overrides) {
    std::vector<double> position, kp, kd;
    for (const auto& name : sim_->jointNames()) {
      JointTarget t = config_.holdTarget(name);
      auto it = overrides.find(name);
      if (it != overrides.end()) t.position = it->second;
      position.push_back(t.position);
      kp.push_back(t.kp);
      kd.push_back(t.kd);
    }
    ASSERT_TRUE(sim_->servos().command(sim_->jointNames(), position, {}, {}, kp, kd, nullptr));
  }

  std::map<std::string, double> closedLeftHand(double shoulder_pitch = 0.0) {
    return {{"left_index_flex", 1.2},
            {"left_middle_flex", 1.2},
            {"left_ring_flex", 1.2},
            {"left_pinky_flex", 1.2},
            {"left_shoulder_pitch", shoulder_pitch}};
  }

  Eigen::Matrix3d cubeInPalm() {
    Eigen::Isometry3d palm;
    sim_->framePose("left_palm_frame", palm);
    return palm.linear().transpose() * state(*sim_, "cube").pose.linear();
  }

  double cubeToPalm() {
    Eigen::Isometry3d palm;
    sim_->framePose("left_palm_frame", palm);
    return (state(*sim_, "cube").pose.translation() - palm.translation()).norm();
  }

  RobotConfig config_;
  std::unique_ptr<PhysicsWorld> sim_;
  Eigen::Isometry3d cube_pose_;
};
}  // namespace

TEST_F(GraspTest, OpenHandDoesNotHoldAndTheCubeFalls) {
  stepFor(*sim_, 1.0);
  EXPECT_EQ(state(*sim_, "cube").held_by, "");
  EXPECT_LT(state(*sim_, "cube").pose.translation().z(), 0.05);
}

TEST_F(GraspTest, ClosingHandHoldsTheCubeCarriesItAndOpeningReleasesIt) {
  command(closedLeftHand());
  stepFor(*sim_, 0.3);
  ASSERT_EQ(state(*sim_, "cube").held_by, "left");
  const double gap = cubeToPalm();
  const Eigen::Matrix3d relative = cubeInPalm();
  EXPECT_NEAR(Eigen::AngleAxisd(relative).angle(), 0.5, 0.05);  // held as it was touched
  const double z0 = state(*sim_, "cube").pose.translation().z();

  command(closedLeftHand(-1.0));  // swing the arm forward and up
  stepFor(*sim_, 1.5);
  EXPECT_EQ(state(*sim_, "cube").held_by, "left");
  EXPECT_GT(state(*sim_, "cube").pose.translation().z(), z0 + 0.15);
  EXPECT_NEAR(cubeToPalm(), gap, 0.01);  // it moved with the hand
  // Orientation may creep a little under a fast swing, as in a real grasp; it must not snap.
  EXPECT_LT(Eigen::AngleAxisd(relative.transpose() * cubeInPalm()).angle(), 0.15);

  command({{"left_shoulder_pitch", -1.0}});  // fingers open
  stepFor(*sim_, 0.1);
  EXPECT_EQ(state(*sim_, "cube").held_by, "");
  EXPECT_TRUE(stepUntil(*sim_, 2.0, [&] { return state(*sim_, "cube").pose.translation().z() < 0.05; }));
}

TEST_F(GraspTest, PullingHarderThanTheGripTearsTheObjectOut) {
  command(closedLeftHand());
  stepFor(*sim_, 0.3);
  ASSERT_EQ(state(*sim_, "cube").held_by, "left");
  std::string error;
  // 150 N grip: 40 N is held, 400 N tears the cube away.
  ASSERT_TRUE(sim_->applyWrench("cube", {0, 0, -40.0}, {}, {}, true, 0.3, &error));
  stepFor(*sim_, 0.3);
  EXPECT_EQ(state(*sim_, "cube").held_by, "left");
  ASSERT_TRUE(sim_->applyWrench("cube", {0, -400.0, 0}, {}, {}, true, 0.2, &error));
  EXPECT_TRUE(stepUntil(*sim_, 0.2, [&] { return state(*sim_, "cube").held_by.empty(); }));
}

namespace {
// A floating hand: a palm box and one finger, enough to grasp and move a door lever.
const char* const kHandUrdf = R"(<robot name="hand">
  <link name="palm">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="5e-4" ixy="0" ixz="0" iyy="5e-4" iyz="0" izz="5e-4"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.08 0.03 0.1"/></geometry></collision>
  </link>
  <joint name="finger_flex" type="revolute">
    <parent link="palm"/><child link="finger"/><origin xyz="0 0.03 0.04"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="1.7" effort="1" velocity="5"/>
  </joint>
  <link name="finger">
    <inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.015 0.015 0.05"/></geometry></collision>
  </link>
</robot>)";
}  // namespace

TEST(Grasp, HeldLeverTurnsAndAHeldDoorDragsTheHand) {
  RobotConfig hand;
  hand.urdf_xml = kHandUrdf;
  hand.base_link = "palm";
  hand.sole_frames.clear();
  hand.grasp.hands.push_back({"h", {"palm", "finger"}, {"finger_flex"}});
  WorldDescription world = test::world("door_right_pull");
  // Palm resting on the near handle bar (right pull door, 0.91 m: bar at x -0.125, y 0.27..0.40,
  // z 1.0 +/- 0.011), 8 cm from the lever's spindle.
  world.robot_start.translation() = Eigen::Vector3d(-0.125, 0.30, 1.0 + 0.011 + 0.05 - 0.002);
  PhysicsWorld sim(world, hand);
  PelvisSupport soft;  // a weak spring keeps the free-floating hand from dropping away
  soft.enabled = true;
  soft.linear_stiffness = 100.0;
  soft.linear_damping = 20.0;
  soft.angular_stiffness = 2.0;
  soft.angular_damping = 0.5;
  sim.setPelvisSupport(soft);
  ASSERT_TRUE(sim.servos().command({"finger_flex"}, {1.2}, {}, {}, {0.5}, {0.01}, nullptr));
  stepFor(sim, 0.1);
  ASSERT_EQ(state(sim, "door").held_by, "h");

  std::string error;
  // Push the hand down: through the grasp it turns the lever past its release angle.
  ASSERT_TRUE(sim.applyWrench("robot", {0, 0, -40.0}, {}, {}, true, 2.0, &error)) << error;
  EXPECT_TRUE(stepUntil(sim, 1.0, [&] { return !state(sim, "door").latched; }));
  EXPECT_GT(test::joint(state(sim, "door"), "lever"), 35.0 * M_PI / 180.0);
  // Pull the hand back: the held lever drags the unlatched door open with it.
  ASSERT_TRUE(sim.applyWrench("robot", {-40.0, 0, 0}, {}, {}, true, 1.0, &error)) << error;
  EXPECT_TRUE(stepUntil(sim, 1.0, [&] { return test::joint(state(sim, "door"), "hinge") > 0.1; }));
  EXPECT_EQ(state(sim, "door").held_by, "h");

  ASSERT_TRUE(sim.servos().command({"finger_flex"}, {0.0}, {}, {}, {0.5}, {0.01}, nullptr));
  stepFor(sim, 0.05);
  EXPECT_EQ(state(sim, "door").held_by, "");
}
