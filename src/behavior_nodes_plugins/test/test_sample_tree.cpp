// The paper's sample tree: Action A, Fallback(Try condition | Catch action, Goto A), Action B.
#include "tree_runner.h"

using namespace behavior_nodes_plugins::test_support;

namespace {

std::string sampleTree(bool try_succeeds, int catch_failures = 0) {
  return control("Sequence", "Root",
                 {
                     action("Action A", 1.0),
                     control("Fallback", "Fallback",
                             {
                                 condition("Try condition", try_succeeds),
                                 action("Catch action", 0.5, "Previous", catch_failures),
                                 gotoNode("Goto action", "Action A"),
                             }),
                     action("Action B", 2.0),
                 });
}

}  // namespace

TEST(SampleTree, LeavesAreIndexedAsInThePaper) {
  TreeRunner runner(sampleTree(true));
  const auto& leaves = runner.tree().leaves();
  ASSERT_EQ(leaves.size(), 5u);
  EXPECT_EQ(leaves[0]->definition().name, "Action A");
  EXPECT_EQ(leaves[1]->definition().name, "Try condition");
  EXPECT_EQ(leaves[2]->definition().name, "Catch action");
  EXPECT_EQ(leaves[3]->definition().name, "Goto action");
  EXPECT_EQ(leaves[4]->definition().name, "Action B");
}

TEST(SampleTree, TrySucceedsSoTheCatchIsSkipped) {
  TreeRunner runner(sampleTree(true));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.trace(),
            "0.00 start Action A | 1.00 success Action A | 1.00 start Try condition | 1.00 success Try condition"
            " | 1.00 start Action B | 3.00 success Action B | 3.00 done ");
  EXPECT_FALSE(runner.leaf("Try condition").leaf.hasFailed);
}

TEST(SampleTree, TryFailsSoTheCatchRunsAndGotoRetries) {
  TreeRunner runner(sampleTree(false));
  runner.controls().automaticExecution = true;
  runner.runFor(1.6);
  EXPECT_EQ(runner.trace(),
            "0.00 start Action A | 1.00 success Action A | 1.00 start Try condition | 1.00 failure Try condition"
            " | 1.00 start Catch action | 1.50 success Catch action | 1.50 start Goto action | 1.50 goto Goto action"
            " | 1.50 success Goto action | 1.50 start Action A");
  // A failure in the try does not stop automatic execution; the flag shows it failed.
  EXPECT_TRUE(runner.controls().automaticExecution);
  EXPECT_TRUE(runner.leaf("Try condition").leaf.hasFailed);
  EXPECT_EQ(runner.controls().nextExecutionIndex, 1);

  // Fix the condition live (the operator edits it) and the retry takes the success branch.
  static_cast<TestConditionDefinition&>(runner.leaf("Try condition").definition()).result = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.events.back().kind, "done");
  EXPECT_EQ(runner.events[runner.events.size() - 3].name, "Action B");
  EXPECT_FALSE(runner.leaf("Try condition").leaf.hasFailed);
}

TEST(SampleTree, AFailureInTheCatchStopsAutomaticExecution) {
  TreeRunner runner(sampleTree(false, 1));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.order(),
            "start Action A | success Action A | start Try condition | failure Try condition | start Catch action"
            " | failure Catch action | halted Catch action");
  EXPECT_FALSE(runner.controls().automaticExecution);
  EXPECT_EQ(runner.controls().nextExecutionIndex, 2);
}
