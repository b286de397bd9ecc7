// Swing-foot trajectories: lift-off and touch-down with zero velocity, landing exactly on the
// planned pose, clearing a step, contact flags and weight share consistent with the phases.
#include "humanoid_wbc/swing_trajectory.h"
#include "walking_test_support.h"

namespace humanoid_wbc {
namespace {

using namespace walking_test;

double yawOf(const Eigen::Isometry3d& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }

TEST(SwingTrajectory, StartsAndEndsAtRestOnThePoses) {
  const Eigen::Isometry3d from = solePose(0.0, 0.1, 0.1, 0.0);
  const Eigen::Isometry3d to = solePose(0.4, 0.15, 0.5, 0.1);
  const SwingTrajectory swing(from, to, 0.7, 0.08);
  EXPECT_TRUE(swing.pose(0.0).isApprox(from, 1e-12));
  EXPECT_TRUE(swing.pose(0.7).isApprox(to, 1e-12));
  EXPECT_LT(swing.velocity(1e-6).norm(), 1e-6);
  EXPECT_LT(swing.velocity(0.7 - 1e-6).norm(), 1e-6);
  EXPECT_NEAR(swing.apexHeight(), 0.18, 1e-12);
  EXPECT_NEAR(swing.pose(0.35).translation().z(), 0.18, 1e-12);
}

TEST(SwingTrajectory, VelocityIsTheDerivativeOfThePose) {
  const SwingTrajectory swing(solePose(0, 0.1, 0), solePose(0.35, 0.2, 0.4, -0.05), 0.6, 0.07);
  const double h = 1e-6;
  for (double t = 0.01; t < 0.6; t += 0.013) {
    const Eigen::Isometry3d a = swing.pose(t - h), b = swing.pose(t + h);
    const Eigen::Vector3d linear = (b.translation() - a.translation()) / (2 * h);
    const Eigen::AngleAxisd turn(b.linear() * a.linear().transpose());
    const Eigen::Vector3d angular = turn.axis() * turn.angle() / (2 * h);
    const auto twist = swing.velocity(t);
    EXPECT_LT((twist.head<3>() - linear).norm(), 1e-5) << t;
    EXPECT_LT((twist.tail<3>() - angular).norm(), 1e-5) << t;
  }
}

TEST(SwingTrajectory, LiftsAndLandsVertically) {
  const Eigen::Isometry3d from = solePose(0, 0.1), to = solePose(0.4, 0.1, 0, 0.12);
  const SwingTrajectory swing(from, to, 0.7, 0.06);
  const double vertical = SwingTrajectory::kVerticalFraction * 0.7;
  EXPECT_NEAR(swing.pose(vertical).translation().x(), 0.0, 1e-12);
  EXPECT_NEAR(swing.pose(0.7 - vertical).translation().x(), 0.4, 1e-12);
  // While it moves forward it is above both the start and the raised target.
  for (double t = vertical + 0.01; t < 0.7 - vertical; t += 0.01) {
    const double z = swing.pose(t).translation().z();
    EXPECT_GT(z, 0.0);
    const double x = swing.pose(t).translation().x();
    if (x > 0.05 && x < 0.35) {
      EXPECT_GT(z, 0.12);
    }
  }
}

class SwingInWalk : public ::testing::Test {
 protected:
  SwingInWalk() : generator(parameters, kDt) { resetStanding(generator); }
  WalkingParameters parameters = robotWalkingParameters();
  WalkingPatternGenerator generator;
};

TEST_F(SwingInWalk, FootLandsExactlyOnThePlannedPoseWithZeroVelocity) {
  const double w = parameters.nominal_step_width;
  const Eigen::Isometry3d target = solePose(0.35, w / 2 + 0.03, 0.3, 0.05);
  PlannedFootstep planned = step(FootSide::Left, target);
  planned.swing_duration = 0.8;
  planned.swing_height = 0.1;
  ASSERT_EQ(generator.addFootsteps({planned}, false), "");
  std::vector<WalkingReference> trace;
  std::vector<Eigen::Matrix<double, 6, 1>> velocity;
  double apex = 0.0;
  while (generator.isWalking()) {
    trace.push_back(generator.update());
    velocity.push_back(generator.soleVelocity(FootSide::Left));
    apex = std::max(apex, trace.back().sole[0].translation().z());
    EXPECT_TRUE(trace.back().sole[1].isApprox(solePose(0, -w / 2), 1e-12));
  }
  std::size_t lift = 0, land = 0;
  for (std::size_t i = 1; i < trace.size(); ++i) {
    if (trace[i - 1].in_contact[0] && !trace[i].in_contact[0]) lift = i;
    if (!trace[i - 1].in_contact[0] && trace[i].in_contact[0]) land = i;
  }
  ASSERT_GT(lift, 0u);
  ASSERT_GT(land, lift);
  EXPECT_NEAR((land - lift) * kDt, 0.8, 1e-9);
  EXPECT_TRUE(trace.back().sole[0].isApprox(target, 1e-12));
  EXPECT_TRUE(trace[land].sole[0].isApprox(target, 1e-12));
  EXPECT_NEAR(apex, 0.05 + 0.1, 1e-4);
  // Zero velocity at both ends, by the accessor and by differences of the poses.
  EXPECT_LT(velocity[lift].norm(), 1e-3);
  EXPECT_LT(velocity[land - 1].norm(), 1e-3);
  EXPECT_LT((trace[land].sole[0].translation() - trace[land - 1].sole[0].translation()).norm() / kDt, 1e-3);
  EXPECT_LT((trace[lift].sole[0].translation() - trace[lift - 1].sole[0].translation()).norm() / kDt, 1e-3);
  EXPECT_NEAR(yawOf(trace.back().sole[0]), 0.3, 1e-12);
}

TEST_F(SwingInWalk, SupportShareFollowsThePhases) {
  ASSERT_EQ(generator.addFootsteps(straightPlan(1.0, 0.3, parameters.nominal_step_width), false), "");
  const auto trace = runToRest(generator);
  double largest_jump = 0.0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const auto& r = trace[i];
    ASSERT_TRUE(r.in_contact[0] || r.in_contact[1]);
    if (!r.in_contact[0]) {
      EXPECT_EQ(r.left_support_share, 0.0);
    }
    if (!r.in_contact[1]) {
      EXPECT_EQ(r.left_support_share, 1.0);
    }
    EXPECT_GE(r.left_support_share, 0.0);
    EXPECT_LE(r.left_support_share, 1.0);
    if (i > 0) largest_jump = std::max(largest_jump, std::abs(r.left_support_share - trace[i - 1].left_support_share));
  }
  EXPECT_LT(largest_jump, 0.05);  // continuous: no jump at lift-off or touch-down
  EXPECT_NEAR(trace.back().left_support_share, 0.5, 1e-9);
}

TEST_F(SwingInWalk, StepDownClearsTheStartingSole) {
  const double w = parameters.nominal_step_width;
  ASSERT_EQ(generator.addFootsteps({step(FootSide::Left, solePose(0.3, w / 2, 0, -0.1))}, false), "");
  double lowest_while_over_start = 1.0;
  while (generator.isWalking()) {
    const auto& r = generator.update();
    if (!r.in_contact[0] && r.sole[0].translation().x() < 0.15)
      lowest_while_over_start = std::min(lowest_while_over_start, r.sole[0].translation().z());
  }
  EXPECT_GE(lowest_while_over_start, 0.0);
  EXPECT_NEAR(generator.reference().sole[0].translation().z(), -0.1, 1e-12);
}

}  // namespace
}  // namespace humanoid_wbc
