// WalkingCoordinator: footstep plans' statuses from the generator's events, their expected
// completion, and the corrective steps after a plan, with the measured soles the test chooses.
#include <gtest/gtest.h>

#include <map>

#include "humanoid_wbc/floor_pose.h"
#include "humanoid_wbc/walking_coordinator.h"

namespace humanoid_wbc {
namespace {

constexpr double kDt = 0.002;

class Coordinator : public ::testing::Test {
 protected:
  void start(int max_steps) {
    parameters.stance_correction.max_steps = max_steps;
    coordinator = std::make_unique<WalkingCoordinator>(parameters);
    coordinator->feet().initialize(feet);
    coordinator->standOn(feet, com());
  }
  Eigen::Vector3d com() const {
    Eigen::Vector3d c = 0.5 * (feet[0].translation() + feet[1].translation());
    c.z() = parameters.walking.com_height;
    return c;
  }
  // One tick; the measured soles are where the coordinator puts the feet, moved by `slip`.
  void tick() {
    now += kDt;
    std::array<Eigen::Isometry3d, 2> measured;
    for (int side = 0; side < 2; ++side) {
      measured[side] = coordinator->feet().sole(side);
      measured[side].translation().head<2>() += slip[side];
    }
    const WalkingReference& reference = coordinator->track(now, com_, Eigen::Vector3d::Zero(), measured);
    com_ = reference.com_position;
    std::vector<CommandStatusUpdate> updates;
    coordinator->report(now, measured, com_, &updates);
    for (const CommandStatusUpdate& update : updates) history.push_back({now, update});
  }
  CommandStatusUpdate runUntilDone(double seconds) {
    for (double t = 0; t < seconds; t += kDt) {
      tick();
      if (!history.empty() && history.back().second.state >= CommandState::Completed) break;
    }
    return history.empty() ? CommandStatusUpdate{} : history.back().second;
  }
  std::vector<PlannedFootstep> twoSteps() const {
    std::vector<PlannedFootstep> steps(2);
    for (int side = 0; side < 2; ++side) {
      steps[side].side = static_cast<FootSide>(side);
      steps[side].sole_pose = feet[side];
      steps[side].sole_pose.translation().x() += 0.2;
    }
    return steps;
  }
  ControllerParameters parameters;
  std::array<Eigen::Isometry3d, 2> feet = {floorPose(Eigen::Vector3d(0, 0.1, 0), 0.0),
                                           floorPose(Eigen::Vector3d(0, -0.1, 0), 0.0)};
  std::unique_ptr<WalkingCoordinator> coordinator;
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d slip[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double now = 0.0;
  std::vector<std::pair<double, CommandStatusUpdate>> history;
};

TEST_F(Coordinator, APlanIsQueuedThenExecutesThenCompletesWhenItsStepsAreDown) {
  start(0);
  com_ = com();
  const CommandStatusUpdate queued = coordinator->submit(now, "walk", twoSteps(), false);
  ASSERT_EQ(queued.state, CommandState::Queued) << queued.reason;
  EXPECT_TRUE(coordinator->plansRunning());
  EXPECT_TRUE(coordinator->walking());
  const CommandStatusUpdate done = runUntilDone(10.0);
  ASSERT_EQ(done.state, CommandState::Completed);
  ASSERT_EQ(history.size(), 2u);
  EXPECT_EQ(history[0].second.state, CommandState::Executing);
  // Both steps from standing: the first weight shift, two swings, a transfer, the last transfer.
  const WalkingParameters& w = parameters.walking;
  const double plan = std::max(w.default_transfer_duration, w.initial_transfer_duration) +
                      2 * w.default_swing_duration + w.default_transfer_duration + w.final_transfer_duration;
  EXPECT_NEAR(queued.expected_completion, plan, 2 * kDt);
  EXPECT_NEAR(history[0].second.expected_completion, queued.expected_completion, 2 * kDt);
  EXPECT_NEAR(history.back().first, queued.expected_completion, 2 * kDt);
  EXPECT_LT(done.position_error, 1e-9);  // the feet stand where the plan put them
  EXPECT_FALSE(coordinator->plansRunning());
}

TEST_F(Coordinator, ARefusedPlanFailsWithTheGeneratorsReason) {
  start(0);
  std::vector<PlannedFootstep> steps = twoSteps();
  steps[0].sole_pose.translation().x() += 2.0;
  const CommandStatusUpdate refused = coordinator->submit(now, "far", steps, false);
  EXPECT_EQ(refused.state, CommandState::Failed);
  EXPECT_EQ(refused.reason.rfind("footstep plan 'far': ", 0), 0u) << refused.reason;
  EXPECT_FALSE(coordinator->plansRunning());
}

TEST_F(Coordinator, CorrectiveStepsUpdateTheExpectedCompletionAndStayWithinTheFirstEstimate) {
  start(3);
  com_ = com();
  // The left foot always lands 3 cm behind where the legs put it: the first correction misses by
  // that much, the second aims past by it and lands on the plan.
  slip[0] = Eigen::Vector2d(-0.03, 0.0);
  const CommandStatusUpdate queued = coordinator->submit(now, "walk", twoSteps(), false);
  ASSERT_EQ(queued.state, CommandState::Queued);
  const CommandStatusUpdate done = runUntilDone(30.0);
  ASSERT_EQ(done.state, CommandState::Completed);
  EXPECT_LT(done.position_error, parameters.stance_correction.position_tolerance);
  // Executing at the first lift-off, then once as each corrective step begins.
  std::vector<std::pair<double, CommandStatusUpdate>> executing;
  for (const auto& entry : history)
    if (entry.second.state == CommandState::Executing) executing.push_back(entry);
  ASSERT_EQ(executing.size(), 3u);
  const double worst = queued.expected_completion;
  EXPECT_NEAR(executing[0].second.expected_completion, worst, 2 * kDt);
  for (size_t i = 1; i < executing.size(); ++i) {
    const auto& [time, update] = executing[i];
    // This step, then the ones still allowed at the worst case each.
    const double left = (3 - static_cast<int>(i)) * coordinator->correctionStepTime();
    EXPECT_NEAR(update.expected_completion - time, coordinator->correctionStepTime() + left, 2 * kDt);
    EXPECT_LE(update.expected_completion, worst + 2 * kDt) << "correction " << i;
  }
  // Done one corrective step before the worst case.
  EXPECT_NEAR(history.back().first, worst - coordinator->correctionStepTime(), 2 * kDt);
}

TEST_F(Coordinator, AFallFailsEveryRunningPlan) {
  start(0);
  com_ = com();
  ASSERT_EQ(coordinator->submit(now, "walk", twoSteps(), false).state, CommandState::Queued);
  for (int i = 0; i < 10; ++i) tick();
  std::vector<CommandStatusUpdate> updates;
  coordinator->failAll("the robot fell", &updates);
  ASSERT_EQ(updates.size(), 1u);
  EXPECT_EQ(updates[0].state, CommandState::Failed);
  EXPECT_EQ(updates[0].reason, "footstep plan 'walk': the robot fell");
  EXPECT_FALSE(coordinator->plansRunning());
}

TEST_F(Coordinator, StopAbortsANamedPlanOnly) {
  start(0);
  com_ = com();
  ASSERT_EQ(coordinator->submit(now, "walk", twoSteps(), false).state, CommandState::Queued);
  coordinator->stop("other", "stopped");
  tick();
  EXPECT_TRUE(history.empty());
  coordinator->stop("walk", "stopped");
  const CommandStatusUpdate done = runUntilDone(5.0);
  EXPECT_EQ(done.state, CommandState::Aborted);
  EXPECT_EQ(done.reason, "stopped");
}

}  // namespace
}  // namespace humanoid_wbc
