// executeAfter concurrency: a leaf waits only for the leaf it names; switched off, all wait.
#include "tree_runner.h"

using namespace behavior_nodes_plugins::test_support;

TEST(Concurrency, WithoutExecuteAfterLeavesRunOneAfterAnother) {
  TreeRunner runner(control("Sequence", "Root", {action("A", 1.0), action("B", 1.0), action("C", 1.0)}));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(
      runner.trace(),
      "0.00 start A | 1.00 success A | 1.00 start B | 2.00 success B | 2.00 start C | 3.00 success C | 3.00 done ");
}

TEST(Concurrency, BeginningOverlapsALeafWithTheOneBeforeIt) {
  // Walk for 2 s; the arm starts with it; the hand waits only for the arm.
  TreeRunner runner(control("Sequence", "Root",
                            {action("Walk", 2.0), action("Arm", 1.0, "Beginning"), action("Hand", 0.5, "Previous")}));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.trace(),
            "0.00 start Walk | 0.00 start Arm | 1.00 success Arm | 1.00 start Hand | 1.50 success Hand"
            " | 2.00 success Walk | 2.00 done ");
}

TEST(Concurrency, ANamedLeafIsWaitedForWhileOthersRun) {
  TreeRunner runner(control("Sequence", "Root",
                            {action("Walk", 2.0), action("Look", 0.5, "Beginning"), action("Reach", 1.0, "Walk")}));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.trace(),
            "0.00 start Walk | 0.00 start Look | 0.50 success Look | 2.00 success Walk | 2.00 start Reach"
            " | 3.00 success Reach | 3.00 done ");
}

TEST(Concurrency, SwitchedOffGloballyEveryLeafWaitsForAllOthers) {
  TreeRunner runner(control("Sequence", "Root",
                            {action("Walk", 2.0), action("Arm", 1.0, "Beginning"), action("Hand", 0.5, "Previous")}));
  runner.controls().concurrencyEnabled = false;
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.trace(),
            "0.00 start Walk | 2.00 success Walk | 2.00 start Arm | 3.00 success Arm | 3.00 start Hand"
            " | 3.50 success Hand | 3.50 done ");
}

TEST(Concurrency, NextForExecutionIsTheNextConcurrentGroup) {
  TreeRunner runner(control("Sequence", "Root",
                            {action("Walk", 2.0), action("Arm", 1.0, "Beginning"), action("Hand", 0.5, "Previous"),
                             action("Far", 0.5, "Beginning")}));
  runner.tick();
  EXPECT_TRUE(runner.leaf("Walk").leaf.isNextForExecution);
  EXPECT_TRUE(runner.leaf("Arm").leaf.isNextForExecution);
  EXPECT_FALSE(runner.leaf("Hand").leaf.isNextForExecution);
  EXPECT_FALSE(runner.leaf("Far").leaf.isNextForExecution);
  EXPECT_TRUE(runner.tree().root()->isActive);

  runner.controls().concurrencyEnabled = false;
  runner.tick();
  EXPECT_TRUE(runner.leaf("Walk").leaf.isNextForExecution);
  EXPECT_FALSE(runner.leaf("Arm").leaf.isNextForExecution);
}

TEST(Concurrency, TheCatchWaitsForEveryLeafOfAConcurrentTry) {
  TreeRunner runner(control("Sequence", "Root",
                            {
                                control("Fallback", "F",
                                        {
                                            action("Try fast", 1.0, "Previous", 1),
                                            action("Try slow", 2.0, "Beginning"),
                                            action("Catch", 0.5),
                                        }),
                                action("After", 0.5),
                            }));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.trace(),
            "0.00 start Try fast | 0.00 start Try slow | 1.00 failure Try fast | 2.00 success Try slow"
            " | 2.00 start Catch | 2.50 success Catch | 2.50 start After | 3.00 success After | 3.00 done ");
}
