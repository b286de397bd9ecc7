// FallMonitor: when the robot counts as down, the reason it gives, and that a fall is reported once.
#include <gtest/gtest.h>

#include "humanoid_wbc/fall_monitor.h"

namespace humanoid_wbc {
namespace {

Eigen::Isometry3d pelvisAt(double z, double tilt_deg = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().z() = z;
  pose.linear() = Eigen::AngleAxisd(tilt_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return pose;
}

TEST(FallMonitor, StandingIsNoFall) {
  FallMonitor monitor(0.6, 45.0);
  EXPECT_FALSE(monitor.update(pelvisAt(1.0), 0.0));
  EXPECT_FALSE(monitor.update(pelvisAt(1.6, 30.0), 1.0));  // 0.6 m above soles on a step, 30 deg
  EXPECT_TRUE(monitor.reason().empty());
}

TEST(FallMonitor, ALowPelvisIsAFallReportedOnceWithItsHeight) {
  FallMonitor monitor(0.6, 45.0);
  EXPECT_TRUE(monitor.update(pelvisAt(0.55), 0.04));
  EXPECT_EQ(monitor.reason(), "the robot fell (pelvis 0.51 m above the soles, tilted 0 deg)");
  EXPECT_FALSE(monitor.update(pelvisAt(0.3), 0.0));  // still down: no new fall, the first reason
  EXPECT_NE(monitor.reason().find("0.51 m"), std::string::npos);
}

TEST(FallMonitor, ATiltedPelvisIsAFall) {
  FallMonitor monitor(0.6, 45.0);
  EXPECT_TRUE(monitor.update(pelvisAt(1.0, 50.0), 0.0));
  EXPECT_NE(monitor.reason().find("tilted 50 deg"), std::string::npos) << monitor.reason();
}

TEST(FallMonitor, GettingUpClearsTheReasonAndTheNextFallCountsAgain) {
  FallMonitor monitor(0.6, 45.0);
  ASSERT_TRUE(monitor.update(pelvisAt(0.4), 0.0));
  EXPECT_FALSE(monitor.update(pelvisAt(1.0), 0.0));
  EXPECT_TRUE(monitor.reason().empty());
  EXPECT_TRUE(monitor.update(pelvisAt(0.5), 0.0));
}

}  // namespace
}  // namespace humanoid_wbc
