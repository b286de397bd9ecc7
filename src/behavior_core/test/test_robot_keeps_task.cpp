// The robot never depends on an operator: killing operators mid-edit or during automatic execution
// changes nothing on the robot, and an executor restart is seen by operators, which resynchronize.
#include <gtest/gtest.h>

#include <behavior_core/definition_fields.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>

#include "ros_test_support.h"

using namespace behavior_core;
using namespace behavior_core::test_support;

namespace {

const char* kBehavior = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Wait", "name": "One", "duration": 0.5},
  {"type": "Wait", "name": "Two", "duration": 0.5},
  {"type": "Wait", "name": "Three", "duration": 0.5},
  {"type": "Wait", "name": "Four", "duration": 0.5}]})";

std::unique_ptr<ChildProcess> cli(const std::string& executor, std::vector<std::string> command) {
  std::vector<std::string> arguments{"rosrun", "behavior_core", "behavior_cli", "--executor", executor};
  arguments.insert(arguments.end(), command.begin(), command.end());
  return std::make_unique<ChildProcess>(arguments);
}

}  // namespace

TEST(RobotKeepsTask, KillingOperatorsDuringExecutionChangesNothingOnTheRobot) {
  PluginNodeTypeRegistry registry;
  TestBehaviors behaviors(kBehavior);
  auto executor = startExecutor("keep_executor", behaviors);
  ros::NodeHandle handle;
  OperatorReplica observer(handle, "/keep_executor", registry);
  ASSERT_TRUE(observer.waitForSync(20.0));
  auto& tree = observer.replica().tree();

  // An operator process starts automatic execution and exits; another watches and is killed.
  ASSERT_EQ(cli("/keep_executor", {"auto", "on"})->wait(15.0), 0);
  auto watcher = cli("/keep_executor", {"watch"});
  ASSERT_TRUE(spinUntil([&] { return tree.findByName("One")->leaf.isExecuting; }, 3.0));
  watcher->stop(SIGKILL);
  // A third is killed in the middle of an edit.
  auto editor = cli("/keep_executor", {"set", "Four", "duration", "0.25"});
  ros::WallDuration(0.15).sleep();
  editor->stop(SIGKILL);

  // The robot runs the whole sequence on its own.
  ASSERT_TRUE(spinUntil([&] { return tree.findByName("Four")->leaf.isExecuting; }, 6.0));
  ASSERT_TRUE(spinUntil([&] { return !tree.controls().automaticExecution; }, 3.0));
  EXPECT_EQ(tree.controls().nextExecutionIndex, 4);
  for (const NodeState* leaf : tree.leaves()) EXPECT_FALSE(leaf->leaf.hasFailed) << leaf->definition().name;
  double four =
      static_cast<const BoundField<double>*>(tree.findByName("Four")->definition().fields().find("duration"))->value();
  EXPECT_TRUE(four == 0.5 || four == 0.25) << four;  // the killed edit either landed whole or not at all
}

TEST(RobotKeepsTask, AnExecutorRestartIsSeenAndOperatorsResynchronize) {
  PluginNodeTypeRegistry registry;
  TestBehaviors behaviors(kBehavior);
  auto executor = startExecutor("restart_executor", behaviors);
  ros::NodeHandle handle;
  OperatorReplica replica(handle, "/restart_executor", registry);
  ASSERT_TRUE(replica.waitForSync(20.0));
  std::uint64_t first_instance = replica.replica().robotInstance();
  ASSERT_EQ(replica.setField(replica.replica().tree().findByName("Two")->id(), "duration", "2.0"), "");
  ASSERT_TRUE(replica.waitForApplied(3.0).empty());

  executor->stop(SIGKILL);
  executor = startExecutor("restart_executor", behaviors);
  ASSERT_TRUE(spinUntil(
      [&] { return replica.replica().robotInstance() != first_instance && replica.replica().synchronized(); }, 20.0));
  // The restarted executor loaded the file again: the unsaved edit is gone on every side.
  const NodeState* two = replica.replica().tree().findByName("Two");
  ASSERT_NE(two, nullptr);
  EXPECT_DOUBLE_EQ(static_cast<const BoundField<double>*>(two->definition().fields().find("duration"))->value(), 0.5);
  EXPECT_EQ(replica.replica().tree().leaves().size(), 4u);
}
