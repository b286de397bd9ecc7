// The expected completion the controller reports with each queued or executing status: body-part
// commands their duration from their start (queued ones after what runs before them), leg
// commands the weight shift first, footstep plans their steps plus the worst case of their
// corrective steps; a command running late reports now plus one status period.
#include <gtest/gtest.h>

#include "controller_loop.h"

namespace humanoid_wbc {
namespace {

constexpr double kTick = 0.002;

class ExpectedCompletion : public test::ControllerLoop {
 protected:
  // The first status of `id` in `state`, with the time it was reported.
  std::pair<double, CommandStatusUpdate> first(const std::string& id, CommandState wanted) {
    for (const auto& entry : history[id])
      if (entry.second.state == wanted) return entry;
    ADD_FAILURE() << id << " never reported state " << static_cast<int>(wanted);
    return {};
  }
  // When `id` reached its final state.
  double finishedAt(const std::string& id) {
    for (const auto& entry : history[id])
      if (entry.second.state >= CommandState::Completed) return entry.first;
    ADD_FAILURE() << id << " never finished";
    return 0.0;
  }
  // Every queued or executing status of `id` expects to finish after it was reported.
  void expectNeverInThePast(const std::string& id) {
    for (const auto& [time, update] : history[id]) {
      if (update.state >= CommandState::Completed) {
        EXPECT_EQ(update.expected_completion, 0.0) << id;
        continue;
      }
      EXPECT_GT(update.expected_completion, time - kTick) << id << " at " << time;
    }
  }
};

TEST_F(ExpectedCompletion, AJointspaceCommandExpectsItsDurationFromItsStart) {
  controller->submit(neckTurn("look", 0.5));
  ASSERT_EQ(runUntilDone("look", 3.0).state, CommandState::Completed);
  const auto [start, executing] = first("look", CommandState::Executing);
  EXPECT_NEAR(executing.expected_completion, start + 0.5, 1e-9);
  EXPECT_NEAR(finishedAt("look"), executing.expected_completion, 2 * kTick);  // the perfect robot is on time
  expectNeverInThePast("look");
}

TEST_F(ExpectedCompletion, AQueuedCommandExpectsToFinishAfterTheOneBeforeIt) {
  controller->submit(palmGoal("first", BodyPart::LeftArm, {0.1, 0.0, 0.1}));  // 1 s
  tick();
  PartCommand second = palmGoal("second", BodyPart::LeftArm, {0.1, 0.05, 0.1});
  second.queue = true;
  second.duration = 0.8;
  controller->submit(second);
  tick();
  const auto [submitted, queued] = first("second", CommandState::Queued);
  const double first_end = first("first", CommandState::Executing).second.expected_completion;
  EXPECT_NEAR(queued.expected_completion, first_end + 0.8, 1e-9);
  ASSERT_EQ(runUntilDone("second", 5.0).state, CommandState::Completed);
  // It starts the tick after the first completes: within a few ticks of the estimate.
  EXPECT_NEAR(finishedAt("second"), queued.expected_completion, 3 * kTick);
  expectNeverInThePast("second");
}

TEST_F(ExpectedCompletion, ACommandWhoseDurationDependsOnTheDistanceCannotTellWhileQueued) {
  controller->submit(palmGoal("first", BodyPart::LeftArm, {0.1, 0.0, 0.1}));
  tick();
  PartCommand second = palmGoal("second", BodyPart::LeftArm, {0.1, 0.05, 0.1});
  second.queue = true;
  second.duration = 0.0;  // from the distance at the default speed, once it starts
  controller->submit(second);
  tick();
  EXPECT_EQ(first("second", CommandState::Queued).second.expected_completion, 0.0);
  ASSERT_EQ(runUntilDone("second", 5.0).state, CommandState::Completed);
  const auto [start, executing] = first("second", CommandState::Executing);
  EXPECT_GT(executing.expected_completion, start);
}

TEST_F(ExpectedCompletion, ALegCommandCountsTheWeightShiftFirst) {
  const RobotModel& model = controller->model();
  const Eigen::Isometry3d left = model.linkPose(model.linkIndex("left_sole_frame"));
  for (int i = 0; i < 500; ++i) tick();  // the start's weight shift between the feet ends
  const PartCommand lift = leftSoleTo("lift", Eigen::Translation3d(0, 0, 0.05) * left, 1.0);
  PartCommand lower = leftSoleTo("lower", left, 1.0);
  lower.queue = true;
  const double submitted = state.time - kTick;  // the controller's clock at submission
  controller->submit(lift);
  controller->submit(lower);
  tick();
  // The lower waits for the weight shift (1 s), the lift (1 s), then takes its own second.
  const auto queued = first("lower", CommandState::Queued).second;
  EXPECT_NEAR(queued.expected_completion, submitted + 3.0, 2 * kTick);
  ASSERT_EQ(runUntilDone("lift", 4.0).state, CommandState::Completed);
  const auto [start, executing] = first("lift", CommandState::Executing);
  EXPECT_GE(start, submitted + 1.0 - kTick);  // after the weight shift
  EXPECT_NEAR(executing.expected_completion, start + 1.0, 1e-9);
  ASSERT_EQ(runUntilDone("lower", 4.0).state, CommandState::Completed);
  EXPECT_NEAR(finishedAt("lower"), queued.expected_completion, 5 * kTick);
  expectNeverInThePast("lift");
  expectNeverInThePast("lower");
}

TEST_F(ExpectedCompletion, ACommandRunningLateExpectsNowPlusOneStatusPeriod) {
  controller->submit(palmGoal("far", BodyPart::RightArm, {1.2, -0.3, 0.0}));  // out of reach, 1 s
  ASSERT_EQ(runUntilDone("far", 5.0).state, CommandState::Failed);
  const double end = first("far", CommandState::Executing).second.expected_completion;
  int late = 0;
  for (const auto& [time, update] : history["far"]) {
    if (update.state != CommandState::Executing || time < end) continue;
    EXPECT_NEAR(update.expected_completion, time + 0.1, 1e-9);  // status_period
    ++late;
  }
  EXPECT_GT(late, 5);  // settling for settle_time after the duration, reported at 10 Hz
  expectNeverInThePast("far");
}

TEST_F(ExpectedCompletion, AFootstepPlanWithoutCorrectionsExpectsTheEndOfItsSteps) {
  ControllerParameters parameters = test::testParameters(controller->model());
  parameters.stance_correction.max_steps = 0;
  restartWith(parameters);
  controller->submitFootsteps("walk", {stepAhead(FootSide::Left, 0.1), stepAhead(FootSide::Right, 0.1)}, false);
  ASSERT_EQ(runUntilDone("walk", 10.0).state, CommandState::Completed);
  const CommandStatusUpdate queued = first("walk", CommandState::Queued).second;
  const auto [start, executing] = first("walk", CommandState::Executing);
  const WalkingParameters& w = parameters.walking;
  // From the first lift-off: two swings, one transfer between them, the weight back between the feet.
  EXPECT_NEAR(executing.expected_completion,
              start + 2 * w.default_swing_duration + w.default_transfer_duration + w.final_transfer_duration,
              2 * kTick);
  EXPECT_NEAR(queued.expected_completion, executing.expected_completion, 2 * kTick);
  EXPECT_NEAR(finishedAt("walk"), executing.expected_completion, 2 * kTick);
}

TEST_F(ExpectedCompletion, AFootstepPlanCountsTheWorstCaseOfItsCorrectiveSteps) {
  ControllerParameters parameters = test::testParameters(controller->model());
  parameters.stance_correction.max_steps = 0;
  restartWith(parameters);
  controller->submitFootsteps("plain", {stepAhead(FootSide::Left, 0.1)}, false);
  ASSERT_EQ(runUntilDone("plain", 10.0).state, CommandState::Completed);
  const double plain = first("plain", CommandState::Executing).second.expected_completion -
                       first("plain", CommandState::Executing).first;

  parameters.stance_correction.max_steps = 3;
  restartWith(parameters);
  controller->submitFootsteps("walk", {stepAhead(FootSide::Left, 0.1)}, false);
  ASSERT_EQ(runUntilDone("walk", 20.0).state, CommandState::Completed);
  const auto [start, executing] = first("walk", CommandState::Executing);
  const WalkingParameters& w = parameters.walking;
  const double correction = w.final_transfer_duration +
                            std::max(w.default_transfer_duration, w.initial_transfer_duration) +
                            w.default_swing_duration + w.final_transfer_duration;
  EXPECT_NEAR(executing.expected_completion - start, plain + 3 * correction, 2 * kTick);
  // The perfect robot lands on the plan: no corrective step was needed, it finished early.
  EXPECT_NEAR(finishedAt("walk") - start, plain, 2 * kTick);
}

}  // namespace
}  // namespace humanoid_wbc
