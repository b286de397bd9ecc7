// Footstep queue: feasibility refusals name the step and the limit and queue nothing; events
// arrive in order with their plan's id; override lets the step in the air land; stop stands.
#include "humanoid_wbc/walking_parameter_checks.h"
#include "walking_test_support.h"

namespace humanoid_wbc {
namespace {

using namespace walking_test;
using Kind = FootstepEvent::Kind;

class FootstepQueue : public ::testing::Test {
 protected:
  FootstepQueue() : generator(parameters, kDt) { resetStanding(generator); }

  double w() const { return parameters.nominal_step_width; }

  // Advances until an event of `kind` arrives (collecting all events) or `limit` seconds pass.
  bool runUntil(Kind kind, double limit = 20.0) {
    for (double t = 0.0; t < limit; t += kDt) {
      generator.update();
      bool found = false;
      for (const auto& event : generator.takeEvents()) {
        events.push_back(event);
        found = found || event.kind == kind;
      }
      if (found) return true;
    }
    return false;
  }
  void runToEnd() {
    while (generator.isWalking() && generator.time() < 120.0) runUntil(Kind::PlanCompleted, 1.0);
    for (const auto& event : generator.takeEvents()) events.push_back(event);
  }
  void expectRefused(const std::vector<PlannedFootstep>& plan, const std::string& step_name, const std::string& limit) {
    const std::string why = generator.addFootsteps(plan, false);
    EXPECT_NE(why.find(step_name), std::string::npos) << why;
    EXPECT_NE(why.find(limit), std::string::npos) << why;
    EXPECT_EQ(generator.queuedStepCount(), 0) << why;
    EXPECT_FALSE(generator.isWalking()) << why;
  }

  WalkingParameters parameters = robotWalkingParameters();
  WalkingPatternGenerator generator;
  std::vector<FootstepEvent> events;
};

TEST_F(FootstepQueue, RefusesInfeasibleStepsNamingStepAndLimit) {
  const PlannedFootstep fine = step(FootSide::Left, solePose(0.2, w() / 2));
  expectRefused({fine, step(FootSide::Right, solePose(0.2 + parameters.max_step_length + 0.05, -w() / 2))},
                "step 1 (right)", "max_step_length");
  expectRefused({step(FootSide::Left, solePose(0.1, -w() / 2 + 0.05))}, "step 0 (left)", "min_step_width");
  expectRefused({step(FootSide::Left, solePose(0.1, -0.05))}, "step 0 (left)", "cross");
  expectRefused({step(FootSide::Left, solePose(0.0, -w() / 2 + parameters.max_step_width + 0.05))}, "step 0",
                "max_step_width");
  expectRefused({fine, step(FootSide::Right, solePose(0.2, -w() / 2, 0.9))}, "step 1", "max_step_yaw_deg");
  expectRefused({step(FootSide::Left, solePose(0.1, w() / 2, 0, parameters.max_step_height + 0.05))}, "step 0",
                "max_step_height");
  PlannedFootstep hurried = fine;
  hurried.swing_duration = 0.05;
  expectRefused({hurried}, "step 0", "swing_duration");
  PlannedFootstep broken = fine;
  broken.sole_pose.translation().x() = std::nan("");
  expectRefused({broken}, "step 0", "finite");
  EXPECT_NE(generator.addFootsteps({}, false), "");
  EXPECT_TRUE(generator.takeEvents().empty());
}

TEST_F(FootstepQueue, AppendedStepsAreCheckedFromWhereTheQueueLeavesTheFeet) {
  ASSERT_EQ(generator.addFootsteps({step(FootSide::Left, solePose(0.4, w() / 2), "a")}, false), "");
  // 0.4 m from where the right foot stands now, but it is left that moved: fine.
  EXPECT_EQ(generator.addFootsteps({step(FootSide::Right, solePose(0.8, -w() / 2), "b")}, false), "");
  // Left again, 0.85 m ahead of the right foot's queued pose: too long.
  const std::string why = generator.addFootsteps({step(FootSide::Left, solePose(1.65, w() / 2), "c")}, false);
  EXPECT_NE(why.find("max_step_length"), std::string::npos) << why;
  EXPECT_EQ(generator.queuedStepCount(), 2);
}

TEST_F(FootstepQueue, EventsArriveInOrderAndThePlanCompletesBetweenTheFeet) {
  const auto plan = straightPlan(1.0, 0.3, w());
  ASSERT_EQ(generator.addFootsteps(plan, false), "");
  EXPECT_TRUE(generator.isWalking());
  ASSERT_TRUE(runUntil(Kind::PlanCompleted, 30.0));
  ASSERT_EQ(events.size(), 2 * plan.size() + 1);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(events[2 * i].kind, Kind::StepStarted);
    EXPECT_EQ(events[2 * i + 1].kind, Kind::StepLanded);
    EXPECT_EQ(events[2 * i].step_index, static_cast<int>(i));
    EXPECT_EQ(events[2 * i + 1].step_index, static_cast<int>(i));
  }
  for (const auto& event : events) EXPECT_EQ(event.command_id, "plan");
  const WalkingReference& now = generator.reference();
  const Eigen::Vector2d middle = 0.5 * (now.sole[0].translation().head<2>() + now.sole[1].translation().head<2>());
  EXPECT_LT((generator.plannedZmp() - middle).norm(), 1e-9);
  EXPECT_NEAR(now.left_support_share, 0.5, 1e-9);
  EXPECT_FALSE(generator.isWalking());
}

TEST_F(FootstepQueue, OverrideLetsTheStepInTheAirLand) {
  ASSERT_EQ(generator.addFootsteps(straightPlan(2.0, 0.3, w()), false), "");
  ASSERT_TRUE(runUntil(Kind::StepStarted));
  events.clear();
  const std::vector<PlannedFootstep> replacement = {step(FootSide::Right, solePose(0.3, -w() / 2), "new"),
                                                    step(FootSide::Left, solePose(0.3, w() / 2), "new")};
  ASSERT_EQ(generator.addFootsteps(replacement, true), "");
  for (const auto& event : generator.takeEvents()) events.push_back(event);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, Kind::PlanAborted);
  EXPECT_EQ(events[0].command_id, "plan");
  EXPECT_NE(events[0].reason.find("new"), std::string::npos) << events[0].reason;
  EXPECT_FALSE(generator.reference().in_contact[0]);  // the left foot is still in the air
  runToEnd();
  const std::vector<std::pair<Kind, std::string>> expected = {
      {Kind::PlanAborted, "plan"}, {Kind::StepLanded, "plan"}, {Kind::StepStarted, "new"},  {Kind::StepLanded, "new"},
      {Kind::StepStarted, "new"},  {Kind::StepLanded, "new"},  {Kind::PlanCompleted, "new"}};
  ASSERT_EQ(events.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(events[i].kind, expected[i].first) << i;
    EXPECT_EQ(events[i].command_id, expected[i].second) << i;
  }
  // The left foot landed at the old plan's first step (0.3), then the new plan put it at 0.3.
  EXPECT_NEAR(generator.reference().sole[0].translation().x(), 0.3, 1e-12);
  EXPECT_NEAR(generator.reference().sole[1].translation().x(), 0.3, 1e-12);
}

TEST_F(FootstepQueue, OverrideBeforeLiftOffDropsTheWholeOldPlan) {
  ASSERT_EQ(generator.addFootsteps(straightPlan(2.0, 0.3, w()), false), "");
  for (int i = 0; i < 50; ++i) generator.update();  // still shifting the weight
  ASSERT_EQ(generator.addFootsteps({step(FootSide::Right, solePose(0.2, -w() / 2), "new")}, true), "");
  runToEnd();
  ASSERT_GE(events.size(), 4u);
  EXPECT_EQ(events[0].kind, Kind::PlanAborted);
  EXPECT_EQ(events[1].kind, Kind::StepStarted);
  EXPECT_EQ(events[1].command_id, "new");
  EXPECT_EQ(events.back().kind, Kind::PlanCompleted);
  EXPECT_NEAR(generator.reference().sole[0].translation().x(), 0.0, 1e-12);
  EXPECT_NEAR(generator.reference().sole[1].translation().x(), 0.2, 1e-12);
}

TEST_F(FootstepQueue, StopFinishesTheStepInTheAirThenStands) {
  ASSERT_EQ(generator.addFootsteps(straightPlan(2.0, 0.3, w()), false), "");
  ASSERT_TRUE(runUntil(Kind::StepLanded));
  ASSERT_TRUE(runUntil(Kind::StepStarted));  // the second step is in the air
  events.clear();
  generator.stop("operator stop");
  auto now = generator.takeEvents();
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].kind, Kind::PlanAborted);
  EXPECT_EQ(now[0].reason, "operator stop");
  EXPECT_EQ(generator.queuedStepCount(), 0);
  const auto trace = runToRest(generator);
  now = generator.takeEvents();
  ASSERT_EQ(now.size(), 1u);  // the landing; no completion of an aborted plan
  EXPECT_EQ(now[0].kind, Kind::StepLanded);
  EXPECT_EQ(now[0].step_index, 1);
  const WalkingReference& end = trace.back();
  EXPECT_NEAR(end.sole[1].translation().x(), 0.6, 1e-12);
  const Eigen::Vector2d middle = 0.5 * (end.sole[0].translation().head<2>() + end.sole[1].translation().head<2>());
  EXPECT_LT((end.com_position.head<2>() - middle).norm(), 0.01);
}

TEST_F(FootstepQueue, StopWhileStandingDoesNothing) {
  generator.stop("nothing to stop");
  EXPECT_TRUE(generator.takeEvents().empty());
  EXPECT_FALSE(generator.isWalking());
}

TEST_F(FootstepQueue, TwoStepsOfTheSameFootKeepTheOtherInSupport) {
  ASSERT_EQ(
      generator.addFootsteps(
          {step(FootSide::Left, solePose(0.2, w() / 2)), step(FootSide::Left, solePose(0.35, w() / 2 + 0.05))}, false),
      "");
  const auto trace = runToRest(generator);
  int left_airborne = 0;
  for (const auto& reference : trace) {
    EXPECT_TRUE(reference.in_contact[1]);
    EXPECT_NEAR(reference.sole[1].translation().x(), 0.0, 1e-12);
    if (!reference.in_contact[0]) ++left_airborne;
  }
  EXPECT_NEAR(left_airborne * kDt, 2 * parameters.default_swing_duration, 0.01);
  EXPECT_NEAR(trace.back().sole[0].translation().x(), 0.35, 1e-12);
  const auto events = generator.takeEvents();
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events.back().kind, Kind::PlanCompleted);
}

TEST_F(FootstepQueue, AppendedPlanCompletesTheFirstAtItsLastLanding) {
  ASSERT_EQ(generator.addFootsteps({step(FootSide::Left, solePose(0.3, w() / 2), "a")}, false), "");
  ASSERT_EQ(generator.addFootsteps({step(FootSide::Right, solePose(0.3, -w() / 2), "b")}, false), "");
  runToEnd();
  const std::vector<std::pair<Kind, std::string>> expected = {{Kind::StepStarted, "a"},   {Kind::StepLanded, "a"},
                                                              {Kind::PlanCompleted, "a"}, {Kind::StepStarted, "b"},
                                                              {Kind::StepLanded, "b"},    {Kind::PlanCompleted, "b"}};
  ASSERT_EQ(events.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(events[i].kind, expected[i].first) << i;
    EXPECT_EQ(events[i].command_id, expected[i].second) << i;
  }
}

TEST_F(FootstepQueue, StepsAddedToAPlanWhileItSettlesCompleteItLater) {
  ASSERT_EQ(generator.addFootsteps({step(FootSide::Left, solePose(0.3, w() / 2))}, false), "");
  ASSERT_TRUE(runUntil(Kind::StepLanded));
  for (int i = 0; i < 100; ++i) generator.update();  // into the final transfer
  ASSERT_TRUE(generator.takeEvents().empty());
  ASSERT_EQ(generator.addFootsteps({step(FootSide::Right, solePose(0.3, -w() / 2))}, false), "");
  runToEnd();
  const std::vector<Kind> expected = {Kind::StepStarted, Kind::StepLanded, Kind::StepStarted, Kind::StepLanded,
                                      Kind::PlanCompleted};
  ASSERT_EQ(events.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(events[i].kind, expected[i]) << i;
  EXPECT_EQ(events.back().step_index, 2);  // both steps landed
}

TEST_F(FootstepQueue, ResetAbortsWhatIsQueued) {
  ASSERT_EQ(generator.addFootsteps(straightPlan(1.0, 0.3, w()), false), "");
  for (int i = 0; i < 100; ++i) generator.update();
  resetStanding(generator);
  const auto events = generator.takeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, Kind::PlanAborted);
  EXPECT_FALSE(generator.isWalking());
  EXPECT_EQ(generator.queuedStepCount(), 0);
}

TEST(WalkingParameterChecks, TheRobotConfigIsComplete) {
  EXPECT_EQ(checkWalkingParameters(robotWalkingParameters()), "");  // and has every field
  robotBalanceParameters();
}

TEST(WalkingParameterChecks, RefusesMeaninglessParametersByName) {
  WalkingParameters p;
  p.default_swing_duration = 0.0;
  try {
    WalkingPatternGenerator generator(p, kDt);
    ADD_FAILURE() << "accepted a zero swing duration";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("default_swing_duration"), std::string::npos) << e.what();
  }
  p = WalkingParameters();
  p.preview_horizon = 0.1;
  EXPECT_THROW(WalkingPatternGenerator(p, kDt), std::invalid_argument);
  EXPECT_THROW(WalkingPatternGenerator(WalkingParameters(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace humanoid_wbc
