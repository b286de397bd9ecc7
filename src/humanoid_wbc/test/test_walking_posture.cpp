// WalkingPosture: the pelvis drop blends in while plans run and out after, over its blend time.
#include <gtest/gtest.h>

#include "humanoid_wbc/walking_posture.h"

namespace humanoid_wbc {
namespace {

constexpr double kDt = 0.002;

TEST(WalkingPosture, BlendsTheDropInWhilePlansRunAndOutAfter) {
  WalkingPosture posture(kDt, 0.03, 0.6);
  EXPECT_DOUBLE_EQ(posture.pelvisDrop(), 0.0);
  for (int i = 0; i < 150; ++i) posture.update(true);  // half the blend time
  EXPECT_NEAR(posture.pelvisDrop(), 0.015, 1e-4);      // minimum jerk: half way
  for (int i = 0; i < 1000; ++i) posture.update(true);
  EXPECT_DOUBLE_EQ(posture.blend(), 1.0);
  EXPECT_DOUBLE_EQ(posture.pelvisDrop(), 0.03);
  int ticks = 0;
  while (posture.blend() > 0 && ticks < 10000) {
    posture.update(false);
    ++ticks;
  }
  EXPECT_NEAR(ticks * kDt, 0.6, 2 * kDt);
  EXPECT_DOUBLE_EQ(posture.pelvisDrop(), 0.0);
}

TEST(WalkingPosture, NoDropConfiguredKeepsTheStandingHeight) {
  WalkingPosture posture(kDt, 0.0, 0.6);
  for (int i = 0; i < 1000; ++i) posture.update(true);
  EXPECT_DOUBLE_EQ(posture.pelvisDrop(), 0.0);
}

}  // namespace
}  // namespace humanoid_wbc
