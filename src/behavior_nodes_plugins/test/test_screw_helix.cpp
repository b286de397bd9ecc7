// The screw primitive's helix: geometry, waypoint spacing and timing from the speed limits.
#include <gtest/gtest.h>

#include <cmath>

#include "behavior_nodes_plugins/pose_math.h"
#include "behavior_nodes_plugins/screw_helix.h"

using namespace behavior_nodes_plugins;

namespace {

// A lever turning about a horizontal axis along world x through (1, 0, 1); the palm holds the
// handle 0.1 m from the axis.
Eigen::Isometry3d axisPose() { return poseFromXyzRpyDeg(1.0, 0.0, 1.0, 0.0, 0.0, 0.0); }
Eigen::Isometry3d palmPose() { return poseFromXyzRpyDeg(0.9, 0.1, 1.0, 10.0, -20.0, 30.0); }

double distanceFromXAxisThrough(const Eigen::Vector3d& point, const Eigen::Vector3d& axis_point) {
  const Eigen::Vector3d offset = point - axis_point;
  return std::hypot(offset.y(), offset.z());
}

}  // namespace

TEST(ScrewHelix, AQuarterTurnKeepsTheRadiusAndEndsAtTheRotatedPose) {
  const ScrewMotion motion = screwAboutPoseX(axisPose(), 0.0, degreesToRadians(-90.0), 0.2, degreesToRadians(45.0));
  TimedWaypoints trajectory;
  ASSERT_EQ(planScrewHelix(palmPose(), motion, trajectory), "");
  ASSERT_GE(trajectory.poses.size(), 18u);  // 90 deg in steps of at most 5 deg
  const double radius = distanceFromXAxisThrough(palmPose().translation(), axisPose().translation());
  for (const auto& pose : trajectory.poses) {
    EXPECT_NEAR(distanceFromXAxisThrough(pose.translation(), axisPose().translation()), radius, 1e-9);
    EXPECT_NEAR(pose.translation().x(), 0.9, 1e-9);  // no slide along the axis
  }
  // A turn of -90 deg about +x takes the handle from +y (0.1 m beside the axis) to -z below it.
  const Eigen::Isometry3d& end = trajectory.poses.back();
  EXPECT_TRUE(end.translation().isApprox(Eigen::Vector3d(0.9, 0.0, 0.9), 1e-9)) << end.translation().transpose();
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(degreesToRadians(-90.0), Eigen::Vector3d::UnitX()).toRotationMatrix() * palmPose().linear();
  EXPECT_TRUE(end.linear().isApprox(expected, 1e-9));
}

TEST(ScrewHelix, WaypointTimesRespectBothSpeedLimits) {
  for (double linear : {0.02, 0.5}) {  // the first binds the palm speed, the second the turning speed
    const double angular = degreesToRadians(30.0);
    const ScrewMotion motion = screwAboutPoseX(axisPose(), 0.05, degreesToRadians(120.0), linear, angular);
    TimedWaypoints trajectory;
    ASSERT_EQ(planScrewHelix(palmPose(), motion, trajectory), "");
    Eigen::Isometry3d previous = palmPose();
    double previous_time = 0.0;
    double fastest_linear = 0.0, fastest_angular = 0.0;
    for (std::size_t i = 0; i < trajectory.poses.size(); ++i) {
      const double dt = trajectory.times[i] - previous_time;
      ASSERT_GT(dt, 0.0);
      const double distance = (trajectory.poses[i].translation() - previous.translation()).norm();
      const double angle = Eigen::AngleAxisd(previous.linear().transpose() * trajectory.poses[i].linear()).angle();
      fastest_linear = std::max(fastest_linear, distance / dt);
      fastest_angular = std::max(fastest_angular, angle / dt);
      previous = trajectory.poses[i];
      previous_time = trajectory.times[i];
    }
    EXPECT_LE(fastest_linear, linear * (1.0 + 1e-6));
    EXPECT_LE(fastest_angular, angular * (1.0 + 1e-6));
    // One of the two limits is reached (the chords are slightly shorter than the arcs).
    EXPECT_TRUE(fastest_linear > linear * 0.99 || fastest_angular > angular * 0.99)
        << fastest_linear << " " << fastest_angular;
  }
}

TEST(ScrewHelix, TranslationSlidesAlongTheAxisInProportion) {
  // An axis along world z (yaw 0, pitch -90 turns x up): a helix rising 0.2 m while turning 180 deg.
  const Eigen::Isometry3d axis = poseFromXyzRpyDeg(0.0, 0.0, 0.0, 0.0, -90.0, 0.0);
  const Eigen::Isometry3d start = poseFromXyzRpyDeg(0.3, 0.0, 0.5, 0.0, 0.0, 0.0);
  const ScrewMotion motion = screwAboutPoseX(axis, 0.2, M_PI, 1.0, 1.0);
  TimedWaypoints trajectory;
  ASSERT_EQ(planScrewHelix(start, motion, trajectory), "");
  for (std::size_t i = 0; i < trajectory.poses.size(); ++i) {
    const double s = trajectory.times[i] / trajectory.duration();
    const Eigen::Vector3d p = trajectory.poses[i].translation();
    EXPECT_NEAR(p.z(), 0.5 + 0.2 * s, 1e-9);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.3, 1e-9);
    EXPECT_NEAR(wrapAngle(std::atan2(p.y(), p.x()) - M_PI * s), 0.0, 1e-9);
  }
  EXPECT_TRUE(trajectory.poses.back().translation().isApprox(Eigen::Vector3d(-0.3, 0.0, 0.7), 1e-9));
}

TEST(ScrewHelix, AnEmptyMotionOrABadSpeedIsRefusedWithAReason) {
  TimedWaypoints trajectory;
  EXPECT_EQ(planScrewHelix(palmPose(), screwAboutPoseX(axisPose(), 0.0, 0.0, 0.1, 0.5), trajectory),
            "the screw motion is empty (no rotation, no translation)");
  EXPECT_EQ(planScrewHelix(palmPose(), screwAboutPoseX(axisPose(), 0.1, 0.0, 0.0, 0.5), trajectory),
            "the speed limits must be positive");
  EXPECT_TRUE(trajectory.poses.empty());
}

TEST(ScrewHelix, TheMirrorRulesOfTheScrewFieldsReflectTheWholeMotion) {
  // screwAxisPose mirrors as a Pose (y, roll, yaw negated) and rotationDeg is negated: the helix of
  // the mirrored fields from the mirrored palm is the reflection of the original helix.
  const Eigen::Matrix3d reflect = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  auto mirrored = [&](const Eigen::Isometry3d& pose) {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.translation() = reflect * pose.translation();
    out.linear() = reflect * pose.linear() * reflect;
    return out;
  };
  const std::vector<double> axis = {0.2, 0.3, 1.0, 15.0, -30.0, 60.0};
  const std::vector<double> axis_mirrored = {0.2, -0.3, 1.0, -15.0, -30.0, -60.0};
  const Eigen::Isometry3d palm = poseFromXyzRpyDeg(0.5, 0.1, 0.9, 5.0, 10.0, -20.0);
  const Eigen::Isometry3d end =
      screwPoseAt(palm, screwAboutPoseX(poseFromList(axis), 0.05, degreesToRadians(70.0), 1, 1), 1.0);
  const Eigen::Isometry3d end_mirrored = screwPoseAt(
      mirrored(palm), screwAboutPoseX(poseFromList(axis_mirrored), 0.05, degreesToRadians(-70.0), 1, 1), 1.0);
  EXPECT_TRUE(end_mirrored.isApprox(mirrored(end), 1e-9));
}
