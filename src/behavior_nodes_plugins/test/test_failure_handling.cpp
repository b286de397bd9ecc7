// A failed leaf outside a fallback's try stops automatic execution and becomes next; reset clears flags.
#include "tree_runner.h"

using namespace behavior_nodes_plugins::test_support;

TEST(FailureHandling, AFailureStopsAutomaticExecutionAndPointsAtTheFailedLeaf) {
  TreeRunner runner(control("Sequence", "Root", {action("A", 1.0), action("B", 1.0, "Previous", 1), action("C", 1.0)}));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.trace(), "0.00 start A | 1.00 success A | 1.00 start B | 2.00 failure B | 2.00 halted B");
  EXPECT_FALSE(runner.controls().automaticExecution);
  EXPECT_EQ(runner.controls().nextExecutionIndex, 1);
  EXPECT_TRUE(runner.leaf("B").leaf.hasFailed);
  EXPECT_TRUE(runner.leaf("B").leaf.isNextForExecution);
  EXPECT_FALSE(runner.leaf("C").leaf.isExecuting);
  EXPECT_EQ(runner.leaf("B").log.entries().back().text, "failed");

  // Nothing runs while automatic execution is off.
  runner.runFor(1.0);
  EXPECT_EQ(runner.events.size(), 5u);

  // Retry: the leaf runs again (its second execution succeeds) and the sequence continues.
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.order(),
            "start A | success A | start B | failure B | halted B | start B | success B | start C | success C | done ");
  EXPECT_FALSE(runner.leaf("B").leaf.hasFailed);
}

TEST(FailureHandling, ResetFailuresClearsEveryFlag) {
  TreeRunner runner(control("Sequence", "Root", {action("A", 0.5, "Previous", 1)}));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  ASSERT_TRUE(runner.leaf("A").leaf.hasFailed);
  runner.controls().resetFailuresRequested = true;
  runner.tick();
  EXPECT_FALSE(runner.leaf("A").leaf.hasFailed);
  EXPECT_FALSE(runner.controls().resetFailuresRequested);
  EXPECT_EQ(runner.controls().nextExecutionIndex, 0);
}

TEST(FailureHandling, LeavesRunningAlongsideAFailureFinishTheirMotion) {
  TreeRunner runner(
      control("Sequence", "Root", {action("Walk", 2.0), action("Arm", 0.5, "Beginning", 1), action("Hand", 1.0)}));
  runner.controls().automaticExecution = true;
  runner.runFor(3.0);
  EXPECT_EQ(runner.trace(),
            "0.00 start Walk | 0.00 start Arm | 0.50 failure Arm | 0.50 halted Arm | 2.00 success Walk");
  EXPECT_EQ(runner.controls().nextExecutionIndex, 1);
}

TEST(FailureHandling, HaltAllStopsWhatIsExecuting) {
  TreeRunner runner(control("Sequence", "Root", {action("Walk", 2.0), action("Arm", 2.0, "Beginning")}));
  runner.controls().automaticExecution = true;
  runner.runFor(0.5);
  ASSERT_TRUE(runner.executor().anyExecuting());
  runner.executor().haltAll(runner.now());
  EXPECT_FALSE(runner.executor().anyExecuting());
  EXPECT_FALSE(runner.leaf("Walk").leaf.isExecuting);
  auto* walk = dynamic_cast<TestActionExecutor*>(runner.leaf("Walk").executor());
  ASSERT_NE(walk, nullptr);
  EXPECT_EQ(walk->halts, 1);
}
