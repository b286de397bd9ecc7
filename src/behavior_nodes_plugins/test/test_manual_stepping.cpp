// Single manual steps trigger exactly one leaf; the operator can choose which leaf is next.
#include "tree_runner.h"

using namespace behavior_nodes_plugins::test_support;

TEST(ManualStepping, EachStepTriggersOneLeaf) {
  TreeRunner runner(control("Sequence", "Root", {action("A", 1.0), action("B", 1.0), action("C", 1.0)}));
  runner.runFor(1.0);
  EXPECT_TRUE(runner.events.empty());

  runner.controls().manualStepRequested = true;
  runner.tick();
  EXPECT_FALSE(runner.controls().manualStepRequested);
  EXPECT_TRUE(runner.leaf("A").leaf.isExecuting);
  runner.runFor(2.0);
  EXPECT_EQ(runner.order(), "start A | success A");
  EXPECT_EQ(runner.controls().nextExecutionIndex, 1);
  EXPECT_FALSE(runner.controls().automaticExecution);

  runner.controls().manualStepRequested = true;
  runner.runFor(1.5);
  EXPECT_EQ(runner.order(), "start A | success A | start B | success B");
}

TEST(ManualStepping, TheOperatorPicksTheNextLeaf) {
  TreeRunner runner(control("Sequence", "Root", {action("A", 1.0), action("B", 1.0), action("C", 1.0)}));
  runner.controls().nextExecutionIndex = 2;
  runner.tick();
  EXPECT_TRUE(runner.leaf("C").leaf.isNextForExecution);
  EXPECT_FALSE(runner.leaf("A").leaf.isNextForExecution);
  runner.controls().manualStepRequested = true;
  runner.runFor(1.5);
  EXPECT_EQ(runner.order(), "start C | success C");
  EXPECT_EQ(runner.controls().nextExecutionIndex, 3);
}

TEST(ManualStepping, OutOfRangeIndicesAreClamped) {
  TreeRunner runner(control("Sequence", "Root", {action("A", 1.0)}));
  runner.controls().nextExecutionIndex = 99;
  runner.tick();
  EXPECT_EQ(runner.controls().nextExecutionIndex, 1);
  runner.controls().nextExecutionIndex = -4;
  runner.tick();
  EXPECT_EQ(runner.controls().nextExecutionIndex, 0);
}

TEST(ManualStepping, SteppingASucceededTryMovesPastTheCatch) {
  TreeRunner runner(control("Sequence", "Root",
                            {
                                control("Fallback", "F", {condition("Door open?", true), action("Push", 1.0)}),
                                action("Walk through", 1.0),
                            }));
  runner.controls().manualStepRequested = true;
  runner.tick();
  EXPECT_EQ(runner.order(), "start Door open? | success Door open?");
  runner.tick();
  EXPECT_EQ(runner.controls().nextExecutionIndex, 2);
  EXPECT_TRUE(runner.leaf("Walk through").leaf.isNextForExecution);
}
