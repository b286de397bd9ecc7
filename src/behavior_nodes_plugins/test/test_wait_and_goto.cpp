// The real Wait, Checkpoint and Goto executors.
#include "tree_runner.h"

#include "behavior_nodes_plugins/goto_definition.h"

using namespace behavior_nodes_plugins::test_support;

TEST(WaitAndGoto, WaitSucceedsAfterItsDurationOnTheTickClock) {
  TreeRunner runner(control("Sequence", "Root", {R"({"type": "Wait", "name": "Pause", "duration": 1.5})"}));
  runner.controls().automaticExecution = true;
  runner.runUntilStopped();
  EXPECT_EQ(runner.trace(), "0.00 start Pause | 1.50 success Pause | 1.50 done ");
}

TEST(WaitAndGoto, CheckpointsAndGotosFinishInTheSameTick) {
  TreeRunner runner(control("Sequence", "Root",
                            {
                                R"({"type": "Checkpoint", "name": "Start"})",
                                R"({"type": "Goto", "name": "Skip", "target": "End"})",
                                action("Skipped", 1.0),
                                R"({"type": "Checkpoint", "name": "End"})",
                            }));
  runner.controls().automaticExecution = true;
  runner.tick();
  EXPECT_EQ(runner.trace(),
            "0.00 start Start | 0.00 success Start | 0.00 start Skip | 0.00 goto Skip | 0.00 success Skip"
            " | 0.00 start End | 0.00 success End | 0.00 done ");
}

TEST(WaitAndGoto, ALoopOfInstantLeavesAdvancesOncePerTick) {
  TreeRunner runner(control("Sequence", "Root",
                            {
                                R"({"type": "Checkpoint", "name": "Top"})",
                                R"({"type": "Goto", "name": "Again", "target": "Top"})",
                            }));
  runner.controls().automaticExecution = true;
  runner.runFor(0.5);  // 30 ticks, and it returns
  EXPECT_EQ(runner.events.size(), 30u * 5u);
  EXPECT_TRUE(runner.controls().automaticExecution);
}

TEST(WaitAndGoto, AGotoWhoseTargetDisappearedFailsWithAReason) {
  TreeRunner runner(control("Sequence", "Root",
                            {
                                R"({"type": "Checkpoint", "name": "Top"})",
                                R"({"type": "Goto", "name": "Again", "target": "Top"})",
                            }));
  auto& jump = static_cast<behavior_nodes_plugins::GotoDefinition&>(runner.leaf("Again").definition());
  jump.target = "Nowhere";
  runner.controls().automaticExecution = true;
  runner.tick();
  EXPECT_EQ(runner.order(), "start Top | success Top | start Again | failure Again | halted Again");
  auto log = runner.leaf("Again").log.entries();
  ASSERT_GE(log.size(), 1u);
  EXPECT_EQ(log.front().text, "goto failed: no node named 'Nowhere'");
}
