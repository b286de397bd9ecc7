// A fallback nested in another fallback's catch.
#include "tree_runner.h"

using namespace behavior_nodes_plugins::test_support;

namespace {

std::string nested(bool outer_try, bool inner_try) {
  return control("Sequence", "Root",
                 {
                     control("Fallback", "Outer",
                             {
                                 condition("Outer try", outer_try),
                                 control("Fallback", "Inner",
                                         {
                                             condition("Inner try", inner_try),
                                             action("Inner catch", 0.5),
                                         }),
                                 action("Outer catch", 0.5),
                             }),
                     action("After", 0.5),
                 });
}

}  // namespace

TEST(NestedFallback, OuterTrySucceedsSkipsEverythingInItsCatch) {
  TreeRunner runner(nested(true, false));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.order(), "start Outer try | success Outer try | start After | success After | done ");
}

TEST(NestedFallback, InnerTrySucceedsSkipsOnlyTheInnerCatch) {
  TreeRunner runner(nested(false, true));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.order(),
            "start Outer try | failure Outer try | start Inner try | success Inner try | start Outer catch"
            " | success Outer catch | start After | success After | done ");
}

TEST(NestedFallback, BothTriesFailRunBothCatches) {
  TreeRunner runner(nested(false, false));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.order(),
            "start Outer try | failure Outer try | start Inner try | failure Inner try | start Inner catch"
            " | success Inner catch | start Outer catch | success Outer catch | start After | success After | done ");
  EXPECT_TRUE(runner.leaf("Outer try").leaf.hasFailed);
  EXPECT_TRUE(runner.leaf("Inner try").leaf.hasFailed);
}
