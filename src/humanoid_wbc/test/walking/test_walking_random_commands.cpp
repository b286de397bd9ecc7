// Random command sequences (append, override, stop, bad steps, at random moments): the reference
// stays finite and balanced (ZMP of the CoM in the support polygon), the feet are where the
// events say, every plan ends once, and the robot always comes to rest between its feet.
#include <map>
#include <random>

#include "humanoid_wbc/walking_footstep_feasibility.h"
#include "walking_test_support.h"

namespace humanoid_wbc {
namespace {

using namespace walking_test;
using Kind = FootstepEvent::Kind;

class RandomCommands : public ::testing::TestWithParam<unsigned> {
 protected:
  // A step `side` can take from where the feet will be, with a small chance of being infeasible.
  PlannedFootstep randomStep(FootSide side, const Eigen::Isometry3d feet[2], const std::string& id, bool& feasible) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Eigen::Isometry3d& stance = feet[static_cast<int>(side == FootSide::Left ? FootSide::Right : FootSide::Left)];
    const double dx = -0.15 + 0.5 * unit(random);
    const double outward = 0.16 + 0.18 * unit(random);
    const double yaw = (unit(random) - 0.5) * 0.9;
    feasible = unit(random) > 0.1;
    const double sign = side == FootSide::Left ? 1.0 : -1.0;
    const Eigen::Isometry3d relative = solePose(feasible ? dx : 0.9, sign * outward, yaw);
    return step(side, stance * relative, id);
  }

  std::mt19937 random{GetParam()};
};

TEST_P(RandomCommands, StayBalancedAndConsistent) {
  const WalkingParameters p = robotWalkingParameters();
  WalkingPatternGenerator generator(p, kDt);
  resetStanding(generator);
  BalanceStabilizerParameters polygon_parameters;
  polygon_parameters.zmp_margin = 0.0;
  const BalanceStabilizer polygons(polygon_parameters, p, kDt);

  Eigen::Isometry3d landed[2] = {generator.reference().sole[0], generator.reference().sole[1]};
  std::map<std::string, PlannedFootstep> submitted;  // "id/index" -> step
  std::map<std::string, int> ended;                  // plan id -> completions + aborts
  std::vector<PlannedFootstep> queued;               // what the test believes is queued, in order
  int in_air = -1;                                   // index into `flying` when a foot is up
  PlannedFootstep flying;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<WalkingReference> trace;
  int plans = 0, refused = 0;

  auto feetAfter = [&](bool whole_queue) {
    std::vector<Eigen::Isometry3d> feet = {landed[0], landed[1]};
    if (in_air >= 0) feet[static_cast<int>(flying.side)] = flying.sole_pose;
    if (whole_queue)
      for (const auto& s : queued) feet[static_cast<int>(s.side)] = s.sole_pose;
    return feet;
  };

  for (int command = 0; command < 25; ++command) {
    const double action = unit(random);
    if (action < 0.75) {
      const bool override_queue = action < 0.3;
      const std::string id = "p" + std::to_string(plans++);
      auto feet = feetAfter(!override_queue);
      std::vector<PlannedFootstep> plan;
      bool all_feasible = true;
      FootSide side = unit(random) < 0.5 ? FootSide::Left : FootSide::Right;
      const int count = 1 + static_cast<int>(unit(random) * 4);
      for (int i = 0; i < count; ++i) {
        bool feasible = true;
        Eigen::Isometry3d f[2] = {feet[0], feet[1]};
        plan.push_back(randomStep(side, f, id, feasible));
        all_feasible = all_feasible && feasible;
        feet[static_cast<int>(side)] = plan.back().sole_pose;
        if (unit(random) < 0.85) side = side == FootSide::Left ? FootSide::Right : FootSide::Left;
      }
      const std::string why = generator.addFootsteps(plan, override_queue);
      if (!all_feasible) {
        EXPECT_NE(why, "") << "an infeasible plan was accepted";
      }
      if (!why.empty()) {
        ++refused;
      } else {
        if (override_queue) queued.clear();
        for (std::size_t i = 0; i < plan.size(); ++i) {
          queued.push_back(plan[i]);
          submitted[id + "/" + std::to_string(i)] = plan[i];
        }
      }
    } else if (action < 0.9) {
      generator.stop("random stop");
      queued.clear();
    }
    const int ticks = static_cast<int>(unit(random) * 1500);
    for (int t = 0; t < ticks; ++t) {
      trace.push_back(generator.update());
      for (const auto& e : generator.takeEvents()) {
        const std::string key = e.command_id + "/" + std::to_string(e.step_index);
        if (e.kind == Kind::StepStarted) {
          ASSERT_EQ(in_air, -1) << "two feet in the air";
          ASSERT_TRUE(submitted.count(key)) << key;
          ASSERT_FALSE(queued.empty());
          EXPECT_EQ(queued.front().command_id, e.command_id);
          flying = queued.front();
          queued.erase(queued.begin());
          in_air = 1;
        } else if (e.kind == Kind::StepLanded) {
          ASSERT_EQ(in_air, 1) << "landed without lifting: " << key;
          landed[static_cast<int>(flying.side)] = flattenedPose(flying.sole_pose);
          in_air = -1;
        } else {
          EXPECT_EQ(++ended[e.command_id], 1) << "plan ended twice: " << e.command_id;
        }
      }
      const WalkingReference& r = trace.back();
      ASSERT_TRUE(r.com_position.allFinite());
      EXPECT_EQ(r.in_contact[0] && r.in_contact[1], in_air < 0);
      for (int side = 0; side < 2; ++side)
        if (r.in_contact[side]) {
          ASSERT_TRUE(r.sole[side].isApprox(landed[side], 1e-9));
        }
    }
  }
  generator.stop("end of test");
  const auto rest = runToRest(generator);
  trace.insert(trace.end(), rest.begin(), rest.end());
  EXPECT_FALSE(generator.isWalking());
  for (const auto& e : generator.takeEvents())
    if (e.kind == Kind::PlanCompleted || e.kind == Kind::PlanAborted) ++ended[e.command_id];
  for (const auto& [id, count] : ended) EXPECT_EQ(count, 1) << id;
  EXPECT_GT(plans - refused, 5);

  // The ZMP of the CoM motion stays in the support polygon of the feet in contact.
  int outside = 0;
  for (std::size_t i = 1; i + 1 < trace.size(); ++i) {
    const Eigen::Vector2d acceleration =
        (trace[i + 1].com_position - 2.0 * trace[i].com_position + trace[i - 1].com_position).head<2>() / (kDt * kDt);
    const Eigen::Vector2d zmp = trace[i].com_position.head<2>() - (p.com_height / p.gravity) * acceleration;
    if (!insidePolygon(polygons.supportPolygon(trace[i]), zmp)) ++outside;
  }
  EXPECT_EQ(outside, 0);
  const WalkingReference& end = trace.back();
  const Eigen::Vector2d middle = 0.5 * (end.sole[0].translation().head<2>() + end.sole[1].translation().head<2>());
  EXPECT_LT((end.com_position.head<2>() - middle).norm(), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomCommands, ::testing::Range(1u, 61u));

}  // namespace
}  // namespace humanoid_wbc
