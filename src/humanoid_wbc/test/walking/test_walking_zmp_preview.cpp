// ZMP preview control: the ZMP of the generated CoM (cart-table model, computed back from the
// CoM positions) stays in the support polygon over whole plans, and the CoM comes to rest
// between the feet at the pendulum height.
#include <algorithm>

#include "humanoid_wbc/zmp_preview_controller.h"
#include "walking_test_support.h"

namespace humanoid_wbc {
namespace {

using namespace walking_test;

struct ZmpStatistics {
  double worst_inside_margin = 1e9;  // smallest distance of the ZMP inside the polygon edge
  int outside_samples = 0;
  double max_acceleration_mismatch = 0.0;
};

// ZMP from the CoM by central differences, checked against the support polygon of the feet
// in contact, shrunk by `margin`.
ZmpStatistics checkZmp(const std::vector<WalkingReference>& trace, const WalkingParameters& p, double margin) {
  BalanceStabilizerParameters polygon_parameters;
  polygon_parameters.zmp_margin = margin;
  const BalanceStabilizer polygon_maker(polygon_parameters, p, kDt);
  BalanceStabilizerParameters exact = polygon_parameters;
  exact.zmp_margin = 0.0;
  const BalanceStabilizer exact_polygon(exact, p, kDt);
  ZmpStatistics stats;
  for (std::size_t i = 1; i + 1 < trace.size(); ++i) {
    const Eigen::Vector2d c = trace[i].com_position.head<2>();
    const Eigen::Vector2d acceleration =
        (trace[i + 1].com_position.head<2>() - 2.0 * c + trace[i - 1].com_position.head<2>()) / (kDt * kDt);
    stats.max_acceleration_mismatch =
        std::max(stats.max_acceleration_mismatch, (acceleration - trace[i].com_acceleration.head<2>()).norm());
    const Eigen::Vector2d zmp = c - (p.com_height / p.gravity) * acceleration;
    if (!insidePolygon(polygon_maker.supportPolygon(trace[i]), zmp)) ++stats.outside_samples;
    const auto polygon = exact_polygon.supportPolygon(trace[i]);
    const double distance_out = (BalanceStabilizer::clampToPolygon(polygon, zmp) - zmp).norm();
    double inside = 1e9;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Eigen::Vector2d a = polygon[k], b = polygon[(k + 1) % polygon.size()];
      const Eigen::Vector2d edge = (b - a).normalized();
      inside = std::min(inside, edge.x() * (zmp - a).y() - edge.y() * (zmp - a).x());
    }
    stats.worst_inside_margin = std::min(stats.worst_inside_margin, distance_out > 0.0 ? -distance_out : inside);
  }
  return stats;
}

void expectRestBetweenFeet(const WalkingReference& end, const WalkingParameters& p) {
  const Eigen::Vector2d middle = 0.5 * (end.sole[0].translation().head<2>() + end.sole[1].translation().head<2>());
  EXPECT_LT((end.com_position.head<2>() - middle).norm(), 0.01);
  EXPECT_LT(end.com_velocity.norm(), 0.01);
  const double sole_height = 0.5 * (end.sole[0].translation().z() + end.sole[1].translation().z());
  EXPECT_NEAR(end.com_position.z(), sole_height + p.com_height, 0.005);
  EXPECT_TRUE(end.in_contact[0] && end.in_contact[1]);
  EXPECT_NEAR(end.left_support_share, 0.5, 1e-9);
}

class ZmpPreviewPlans : public ::testing::Test {
 protected:
  void walk(const std::vector<PlannedFootstep>& plan) {
    WalkingPatternGenerator generator(parameters, kDt);
    resetStanding(generator);
    ASSERT_EQ(generator.addFootsteps(plan, false), "");
    trace = runToRest(generator);
    ASSERT_FALSE(generator.isWalking());
    const ZmpStatistics stats = checkZmp(trace, parameters, 0.005);
    EXPECT_EQ(stats.outside_samples, 0) << "worst margin " << stats.worst_inside_margin;
    EXPECT_LT(stats.max_acceleration_mismatch, 0.05);
    expectRestBetweenFeet(trace.back(), parameters);
  }
  WalkingParameters parameters = robotWalkingParameters();
  std::vector<WalkingReference> trace;
};

TEST_F(ZmpPreviewPlans, StraightTwoMetersInThirtyCentimeterSteps) {
  walk(straightPlan(2.0, 0.3, parameters.nominal_step_width));
  EXPECT_NEAR(trace.back().com_position.x(), 2.0, 0.01);
}

TEST_F(ZmpPreviewPlans, StraightTwoMetersInFortyCentimeterSteps) {
  walk(straightPlan(2.0, 0.4, parameters.nominal_step_width));
  EXPECT_NEAR(trace.back().com_position.x(), 2.0, 0.01);
}

TEST_F(ZmpPreviewPlans, SidewaysThirtyCentimeters) {
  walk(sidewaysPlan(0.3, 0.1, parameters.nominal_step_width));
  EXPECT_NEAR(trace.back().com_position.y(), 0.3, 0.01);
}

TEST_F(ZmpPreviewPlans, TurningNinetyDegrees) {
  walk(turningPlan(M_PI / 2, M_PI / 8, parameters.nominal_step_width));
  const Eigen::Isometry3d& left = trace.back().sole[0];
  EXPECT_NEAR(std::atan2(left.linear()(1, 0), left.linear()(0, 0)), M_PI / 2, 1e-9);
}

TEST_F(ZmpPreviewPlans, SingleSupportKeepsTheZmpNearTheStanceSole) {
  walk(straightPlan(2.0, 0.3, parameters.nominal_step_width));
  BalanceStabilizerParameters sole;  // a sole shrunk to a 6 x 6 cm patch around its origin
  sole.sole_front = sole.sole_back = sole.sole_half_width = 0.03;
  sole.zmp_margin = 0.0;
  const BalanceStabilizer patch(sole, parameters, kDt);
  int single_support = 0;
  for (const auto& reference : trace) {
    if (reference.in_contact[0] && reference.in_contact[1]) continue;
    ++single_support;
    EXPECT_TRUE(insidePolygon(patch.supportPolygon(reference), reference.zmp));
  }
  EXPECT_GT(single_support, 1000);
}

TEST_F(ZmpPreviewPlans, AtTheStepLengthLimit) {
  walk(straightPlan(2.0, parameters.max_step_length, parameters.nominal_step_width));
}

TEST_F(ZmpPreviewPlans, AtTheStepYawLimit) {
  const double per_step = (parameters.max_step_yaw_deg - 0.5) * M_PI / 180.0;
  walk(turningPlan(M_PI / 2, per_step, parameters.nominal_step_width));
}

TEST_F(ZmpPreviewPlans, WideSidewaysSteps) {
  walk(sidewaysPlan(0.4, parameters.max_step_width - parameters.nominal_step_width, parameters.nominal_step_width));
}

TEST_F(ZmpPreviewPlans, StartsFromACoMAwayFromTheFeetMiddle) {
  WalkingPatternGenerator generator(parameters, kDt);
  const double w = parameters.nominal_step_width;
  generator.reset(solePose(0, w / 2), solePose(0, -w / 2), Eigen::Vector3d(0.03, -0.02, parameters.com_height - 0.01));
  EXPECT_TRUE(generator.isWalking());  // bringing the CoM over the feet's middle
  trace = runToRest(generator);
  EXPECT_EQ(checkZmp(trace, parameters, 0.005).outside_samples, 0);
  expectRestBetweenFeet(trace.back(), parameters);
}

TEST_F(ZmpPreviewPlans, DefaultParametersWalkToo) {
  parameters = WalkingParameters();
  walk(straightPlan(1.0, 0.3, parameters.nominal_step_width));
}

// Re-planning at any moment (an override to other steps, a stop) never kicks the ZMP out.
TEST_F(ZmpPreviewPlans, OverridesAndStopsAtAnyMomentKeepTheZmpInside) {
  const double w = parameters.nominal_step_width;
  int replanned = 0;
  for (double at = 0.1; at < 4.0; at += 0.23) {
    for (int variant = 0; variant < 3; ++variant) {
      WalkingPatternGenerator generator(parameters, kDt);
      resetStanding(generator);
      ASSERT_EQ(generator.addFootsteps(straightPlan(2.0, 0.35, w), false), "");
      std::vector<WalkingReference> run;
      for (double t = 0.0; t < at; t += kDt) run.push_back(generator.update());
      if (variant == 2) {
        generator.stop("test");
      } else {
        const WalkingReference now = generator.reference();
        const double x = std::max(now.sole[0].translation().x(), now.sole[1].translation().x());
        const FootSide first = variant == 0 ? FootSide::Left : FootSide::Right;
        std::vector<PlannedFootstep> plan;
        plan.push_back(step(first, solePose(x + 0.2, first == FootSide::Left ? w / 2 : -w / 2), "new"));
        const FootSide second = first == FootSide::Left ? FootSide::Right : FootSide::Left;
        plan.push_back(step(second, solePose(x + 0.2, second == FootSide::Left ? w / 2 : -w / 2), "new"));
        const std::string why = generator.addFootsteps(plan, true);
        if (!why.empty()) continue;  // e.g. the foot in the air lands where this one would cross
      }
      ++replanned;
      const auto rest = runToRest(generator);
      run.insert(run.end(), rest.begin(), rest.end());
      const ZmpStatistics stats = checkZmp(run, parameters, 0.005);
      EXPECT_EQ(stats.outside_samples, 0)
          << "re-planned at " << at << " s, variant " << variant << ", worst margin " << stats.worst_inside_margin;
      expectRestBetweenFeet(run.back(), parameters);
    }
  }
  EXPECT_GT(replanned, 40);
}

class ZmpPreviewControlPeriods : public ::testing::TestWithParam<double> {};

TEST_P(ZmpPreviewControlPeriods, WalksAtOtherControlRates) {
  const double dt = GetParam();
  const WalkingParameters parameters = robotWalkingParameters();
  WalkingPatternGenerator generator(parameters, dt);
  resetStanding(generator);
  ASSERT_EQ(generator.addFootsteps(straightPlan(1.0, 0.3, parameters.nominal_step_width), false), "");
  double max_jump = 0.0, max_zmp_error = 0.0;
  Eigen::Vector3d last = generator.reference().com_position;
  for (double t = 0.0; t < 12.0; t += dt) {
    const WalkingReference& r = generator.update();
    max_jump = std::max(max_jump, (r.com_position - last).norm());
    last = r.com_position;
    max_zmp_error = std::max(max_zmp_error, (r.zmp - generator.plannedZmp()).norm());
  }
  EXPECT_FALSE(generator.isWalking());
  EXPECT_NEAR(generator.time(), std::round(12.0 / dt) * dt, 1.5 * dt);
  EXPECT_LT(max_jump, 0.6 * dt);  // below 0.6 m/s
  EXPECT_LT(max_zmp_error, 0.06);
  EXPECT_NEAR(generator.reference().com_position.x(), 1.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Periods, ZmpPreviewControlPeriods, ::testing::Values(0.001, 0.004, 0.005, 0.02));

TEST(ZmpPreviewController, IntegralActionRemovesSteadyStateError) {
  ZmpPreviewController controller(0.01, 0.95, 9.81, 1.6);
  controller.reset(Eigen::Vector2d::Zero());
  const Eigen::Vector2d target(0.1, -0.05);
  std::vector<Eigen::Vector2d> preview(controller.previewLength(), target);
  for (int k = 0; k < 500; ++k) {
    controller.computeJerk(target, preview);
    controller.advance();
  }
  EXPECT_LT((controller.zmp() - target).norm(), 1e-4);
  EXPECT_LT((controller.state().row(0).transpose() - target).norm(), 1e-4);
  EXPECT_LT(controller.state().row(1).norm(), 1e-4);
}

TEST(ZmpPreviewController, PreviewGainsFadeOverTheHorizon) {
  ZmpPreviewController controller(0.01, 0.95, 9.81, 1.6);
  ASSERT_EQ(controller.previewLength(), 160);
  const auto& gains = controller.previewGains();
  double peak = 0.0;
  for (double g : gains) peak = std::max(peak, std::abs(g));
  EXPECT_LT(std::abs(gains.back()), 0.01 * peak);
  EXPECT_GT(controller.integralGain(), 0.0);
}

TEST(ZmpPreviewController, RefusesMeaninglessSetup) {
  EXPECT_THROW(ZmpPreviewController(0.0, 0.95, 9.81, 1.6), std::invalid_argument);
  EXPECT_THROW(ZmpPreviewController(0.01, -1.0, 9.81, 1.6), std::invalid_argument);
  EXPECT_THROW(ZmpPreviewController(0.01, 0.95, 9.81, 0.005), std::invalid_argument);
}

TEST(WalkingHeight, CoMFollowsTheSupportSolesUpAStep) {
  const WalkingParameters p = robotWalkingParameters();
  WalkingPatternGenerator generator(p, kDt);
  resetStanding(generator);
  const double w = p.nominal_step_width;
  ASSERT_EQ(generator.addFootsteps({step(FootSide::Left, solePose(0.3, w / 2, 0, 0.1)),
                                    step(FootSide::Right, solePose(0.3, -w / 2, 0, 0.1))},
                                   false),
            "");
  const auto trace = runToRest(generator);
  expectRestBetweenFeet(trace.back(), p);
  EXPECT_NEAR(trace.back().com_position.z(), 0.1 + p.com_height, 0.005);
  for (std::size_t i = 1; i < trace.size(); ++i)
    EXPECT_LT(std::abs(trace[i].com_position.z() - trace[i - 1].com_position.z()), 0.6 * kDt);
}

}  // namespace
}  // namespace humanoid_wbc
