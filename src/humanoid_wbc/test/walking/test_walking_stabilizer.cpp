// Balance stabilizer: DCM feedback brings a pushed pendulum back to the plan, the commanded ZMP
// never leaves the support polygon, and the correction stays within its limits.
#include "walking_test_support.h"

namespace humanoid_wbc {
namespace {

using namespace walking_test;

WalkingReference standingReference(const WalkingParameters& p) {
  WalkingReference r;
  r.sole[0] = solePose(0, p.nominal_step_width / 2);
  r.sole[1] = solePose(0, -p.nominal_step_width / 2);
  r.com_position << 0.0, 0.0, p.com_height;
  r.zmp.setZero();
  return r;
}

// A linear inverted pendulum whose ZMP is what the stabilizer commands (ideal ZMP tracking by the
// robot's joint servos), pushed at time zero.
struct PushedPendulum {
  PushedPendulum(const WalkingParameters& p, const Eigen::Vector2d& push_velocity) : omega2(p.gravity / p.com_height) {
    com << 0.0, 0.0, p.com_height;
    velocity << push_velocity, 0.0;
  }
  void step(const Eigen::Vector2d& zmp) {
    const Eigen::Vector2d acceleration = omega2 * (com.head<2>() - zmp);
    velocity.head<2>() += acceleration * kDt;
    com.head<2>() += velocity.head<2>() * kDt;
  }
  double omega2;
  Eigen::Vector3d com, velocity;
};

class Stabilizer : public ::testing::Test {
 protected:
  WalkingParameters walking = robotWalkingParameters();
  BalanceStabilizerParameters parameters = robotBalanceParameters();
};

TEST_F(Stabilizer, OnThePlanItChangesNothing) {
  BalanceStabilizer stabilizer(parameters, walking, kDt);
  const WalkingReference r = standingReference(walking);
  for (int i = 0; i < 100; ++i) {
    const auto& out = stabilizer.update(r, r.com_position, r.com_velocity);
    EXPECT_TRUE(out.com_position.isApprox(r.com_position, 1e-12));
    EXPECT_LT((out.commanded_zmp - r.zmp).norm(), 1e-12);
    EXPECT_FALSE(out.zmp_saturated);
  }
}

TEST_F(Stabilizer, DcmFeedbackRecoversFromAPush) {
  BalanceStabilizer stabilizer(parameters, walking, kDt);
  const WalkingReference r = standingReference(walking);
  PushedPendulum pendulum(walking, Eigen::Vector2d(0.15, -0.1));
  PushedPendulum unstabilized(walking, Eigen::Vector2d(0.15, -0.1));
  const double omega = std::sqrt(walking.gravity / walking.com_height);
  const double initial_error = pendulum.velocity.head<2>().norm() / omega;
  double largest_offset = 0.0;
  for (double t = 0.0; t < 3.0; t += kDt) {
    const auto& out = stabilizer.update(r, pendulum.com, pendulum.velocity);
    EXPECT_TRUE(insidePolygon(stabilizer.supportPolygon(r), out.commanded_zmp));
    largest_offset = std::max(largest_offset, (out.com_position - r.com_position).norm());
    pendulum.step(out.commanded_zmp);
    unstabilized.step(r.zmp);
  }
  const auto& out = stabilizer.output();
  EXPECT_LT(out.dcm_error.norm(), 0.01 * initial_error);
  EXPECT_LT(pendulum.com.head<2>().norm(), 0.005);
  EXPECT_GT(unstabilized.com.head<2>().norm(), 1.0);  // without feedback it falls
  EXPECT_GT(largest_offset, 0.001);
  EXPECT_LE(largest_offset, parameters.max_com_offset + 1e-12);
}

// A position-controlled robot that reaches the corrected CoM one tick later: the DCM error of a
// push decays, the correction returns to zero, and the ZMP implied by the commanded CoM motion
// (cart-table model) stays in the support polygon.
TEST_F(Stabilizer, CorrectionSettlesWhenTheRobotFollowsIt) {
  BalanceStabilizer stabilizer(parameters, walking, kDt);
  const WalkingReference r = standingReference(walking);
  Eigen::Vector3d measured = r.com_position + Eigen::Vector3d(0.02, -0.01, 0.0);
  Eigen::Vector3d velocity(0.1, 0.05, 0.0);
  std::vector<Eigen::Vector3d> commanded;
  for (double t = 0.0; t < 5.0; t += kDt) {
    const auto& out = stabilizer.update(r, measured, velocity);
    EXPECT_TRUE(insidePolygon(stabilizer.supportPolygon(r), out.commanded_zmp));
    commanded.push_back(out.com_position);
    velocity = (out.com_position - measured) / kDt;
    measured = out.com_position;
  }
  EXPECT_LT(stabilizer.output().dcm_error.norm(), 1e-4);
  EXPECT_LT((commanded.back() - r.com_position).norm(), 1e-3);
  BalanceStabilizerParameters exact = parameters;
  exact.zmp_margin = 0.0;
  const auto polygon = BalanceStabilizer(exact, walking, kDt).supportPolygon(r);
  const double h_over_g = walking.com_height / walking.gravity;
  for (std::size_t i = 1; i + 1 < commanded.size(); ++i) {
    const Eigen::Vector2d acceleration =
        (commanded[i + 1] - 2.0 * commanded[i] + commanded[i - 1]).head<2>() / (kDt * kDt);
    const Eigen::Vector2d zmp = commanded[i].head<2>() - h_over_g * acceleration;
    EXPECT_TRUE(insidePolygon(polygon, zmp)) << i << ": " << zmp.transpose();
  }
}

// Walking 2 m with a lateral push in single support: the pendulum (ZMP as commanded, always in
// the support polygon of the plan) ends on the plan, while without feedback it would fall.
TEST_F(Stabilizer, KeepsAPushedWalkOnThePlan) {
  WalkingPatternGenerator generator(walking, kDt);
  resetStanding(generator);
  ASSERT_EQ(generator.addFootsteps(straightPlan(2.0, 0.3, walking.nominal_step_width), false), "");
  BalanceStabilizer stabilizer(parameters, walking, kDt);
  PushedPendulum pendulum(walking, Eigen::Vector2d::Zero());
  pendulum.com = generator.reference().com_position;
  bool pushed = false;
  double largest_error = 0.0;
  int saturated = 0;
  while (generator.isWalking() || generator.time() < 12.0) {
    const WalkingReference& r = generator.update();
    if (!pushed && generator.time() > 2.2 && !r.in_contact[0]) {
      pendulum.velocity.y() += 0.12;  // toward the swinging foot, the hard direction
      pushed = true;
    }
    const auto& out = stabilizer.update(r, pendulum.com, pendulum.velocity);
    ASSERT_TRUE(insidePolygon(stabilizer.supportPolygon(r), out.commanded_zmp));
    saturated += out.zmp_saturated ? 1 : 0;
    pendulum.step(out.commanded_zmp);
    pendulum.com.z() = r.com_position.z();
    largest_error = std::max(largest_error, (pendulum.com - r.com_position).head<2>().norm());
    ASSERT_LT(generator.time(), 60.0);
  }
  EXPECT_TRUE(pushed);
  EXPECT_GT(saturated, 0);  // the push needed the edge of the stance sole
  EXPECT_GT(largest_error, 0.005);
  EXPECT_LT(largest_error, 0.1);
  EXPECT_LT((pendulum.com - generator.reference().com_position).head<2>().norm(), 0.005);
}

TEST_F(Stabilizer, ZmpIsClampedToTheStanceSoleInSingleSupport) {
  BalanceStabilizer stabilizer(parameters, walking, kDt);
  WalkingReference r = standingReference(walking);
  r.in_contact[0] = false;  // standing on the right foot
  r.com_position.head<2>() = r.sole[1].translation().head<2>();
  r.zmp = r.com_position.head<2>();
  const Eigen::Vector3d measured = r.com_position + Eigen::Vector3d(0.02, 0.03, 0.0);
  const auto& out = stabilizer.update(r, measured, Eigen::Vector3d(0.5, 0.5, 0.0));
  EXPECT_TRUE(out.zmp_saturated);
  const Eigen::Vector2d local =
      (r.sole[1].inverse() * Eigen::Vector3d(out.commanded_zmp.x(), out.commanded_zmp.y(), 0)).head<2>();
  EXPECT_LE(local.x(), parameters.sole_front - parameters.zmp_margin + 1e-12);
  EXPECT_LE(local.y(), parameters.sole_half_width - parameters.zmp_margin + 1e-12);
  EXPECT_NEAR(local.y(), parameters.sole_half_width - parameters.zmp_margin, 1e-9);
}

TEST_F(Stabilizer, TheCorrectionIsLimited) {
  BalanceStabilizer stabilizer(parameters, walking, kDt);
  const WalkingReference r = standingReference(walking);
  const Eigen::Vector3d far = r.com_position + Eigen::Vector3d(0.3, 0.0, 0.0);
  for (int i = 0; i < 2000; ++i) {
    const auto& out = stabilizer.update(r, far, Eigen::Vector3d::Zero());
    EXPECT_LE((out.com_position - r.com_position).norm(), parameters.max_com_offset + 1e-12);
    EXPECT_LE((out.commanded_zmp - r.zmp).norm(), parameters.max_zmp_offset + 1e-12);
  }
  stabilizer.reset();
  EXPECT_TRUE(stabilizer.update(r, r.com_position, r.com_velocity).com_position.isApprox(r.com_position));
}

TEST_F(Stabilizer, NonFiniteMeasurementsKeepThePlan) {
  BalanceStabilizer stabilizer(parameters, walking, kDt);
  const WalkingReference r = standingReference(walking);
  const Eigen::Vector3d bad(std::nan(""), 0, 0);
  const auto& out = stabilizer.update(r, bad, Eigen::Vector3d::Zero());
  EXPECT_TRUE(out.com_position.allFinite());
  EXPECT_TRUE(out.com_position.isApprox(r.com_position));
}

TEST(SupportPolygon, HullOfBothSolesAndOfOne) {
  BalanceStabilizerParameters p;
  p.zmp_margin = 0.0;
  p.sole_front = 0.15;
  p.sole_back = 0.09;
  p.sole_half_width = 0.055;
  const BalanceStabilizer stabilizer(p, WalkingParameters(), kDt);
  WalkingReference r;
  r.sole[0] = solePose(0.1, 0.1);
  r.sole[1] = solePose(0.0, -0.1);
  const auto both = stabilizer.supportPolygon(r);
  EXPECT_EQ(both.size(), 6u);  // a staggered stance: two corners fall inside the hull
  EXPECT_TRUE(insidePolygon(both, Eigen::Vector2d(0.05, 0.0)));
  EXPECT_TRUE(insidePolygon(both, Eigen::Vector2d(0.24, 0.15)));
  EXPECT_FALSE(insidePolygon(both, Eigen::Vector2d(0.24, -0.1)));
  r.in_contact[1] = false;
  const auto left = stabilizer.supportPolygon(r);
  ASSERT_EQ(left.size(), 4u);
  EXPECT_FALSE(insidePolygon(left, Eigen::Vector2d(0.05, 0.0)));
  const Eigen::Vector2d clamped = BalanceStabilizer::clampToPolygon(left, Eigen::Vector2d(0.5, 0.1));
  EXPECT_NEAR(clamped.x(), 0.25, 1e-12);
  EXPECT_NEAR(clamped.y(), 0.1, 1e-12);
}

TEST(SupportPolygon, RefusesASoleSmallerThanItsMargin) {
  BalanceStabilizerParameters p;
  p.sole_half_width = 0.005;
  p.zmp_margin = 0.01;
  EXPECT_THROW(BalanceStabilizer(p, WalkingParameters(), kDt), std::invalid_argument);
}

}  // namespace
}  // namespace humanoid_wbc
