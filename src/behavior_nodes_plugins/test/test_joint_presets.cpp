// Arm presets and hand grips: names, right-side angles through the mirror signs, grasp threshold.
#include <gtest/gtest.h>

#include <numeric>

#include "behavior_nodes_plugins/joint_presets.h"
#include "behavior_nodes_plugins/pose_math.h"

using namespace behavior_nodes_plugins;

TEST(JointPresets, EveryNamedPresetHasOneAngleAJoint) {
  EXPECT_EQ(armPresetNames(), (std::vector<std::string>{"home", "ready", "tuck"}));
  EXPECT_EQ(handGripNames(), (std::vector<std::string>{"open", "close", "half_close", "pinch"}));
  for (const auto& name : armPresetNames()) EXPECT_EQ(leftArmPreset(name)->size(), 7u) << name;
  for (const auto& name : handGripNames()) EXPECT_EQ(leftHandGrip(name)->size(), 6u) << name;
  EXPECT_FALSE(leftArmPreset("wave"));
  EXPECT_FALSE(leftHandGrip("custom"));
}

TEST(JointPresets, TheRightSideTakesEachAngleTimesItsSign) {
  const std::vector<double> arm_signs = {1, -1, -1, 1, -1, 1, -1};
  const std::vector<double> ready = *leftArmPreset("ready");
  const std::vector<double> right = mirrorJointAngles(ready, arm_signs);
  ASSERT_EQ(right.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(right[i], ready[i] * arm_signs[i]);
  EXPECT_LT(right[1], 0.0);  // the right shoulder rolls outward the other way
  EXPECT_TRUE(mirrorJointAngles(ready, {1, -1}).empty());
}

TEST(JointPresets, OnlyTheCloseGripFlexesTheFingersPastTheSimulatorsGraspThreshold) {
  constexpr double kGraspThreshold = 0.8;  // rad, mean of index..pinky flexion (config/robots/humanoid.yaml)
  auto meanFingerFlexion = [](const std::vector<double>& grip) {
    return degreesToRadians(std::accumulate(grip.begin() + 2, grip.end(), 0.0) / 4.0);
  };
  EXPECT_GT(meanFingerFlexion(*leftHandGrip("close")), kGraspThreshold);
  for (const char* name : {"open", "half_close", "pinch"})
    EXPECT_LT(meanFingerFlexion(*leftHandGrip(name)), kGraspThreshold) << name;
}
