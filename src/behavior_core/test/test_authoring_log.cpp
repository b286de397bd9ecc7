// The executor's edit log on a real master: accepted edits are logged with operator, node, field
// and values before and after, refused ones are not, an automatic run's success is logged, and
// behavior_cli authoring-report reads it back through ~edit_log.
#include <gtest/gtest.h>

#include <filesystem>

#include <behavior_core/edit_log.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>

#include "ros_test_support.h"

using namespace behavior_core;
using namespace behavior_core::test_support;

namespace {

const char* kBehavior = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Wait", "name": "One", "duration": 0.5},
  {"type": "Wait", "name": "Two", "duration": 0.1}]})";

std::string run(const std::string& command) {
  std::string output;
  runCommand(command, output);
  return output;
}

}  // namespace

TEST(AuthoringLog, AcceptedEditsAndRunsAreLoggedAndReported) {
  TestBehaviors behaviors(kBehavior);
  const std::string log = behaviors.path() + "/../authoring_log_" + std::to_string(::getpid()) + ".jsonl";
  std::filesystem::remove(log);
  ChildProcess executor({"rosrun", "behavior_core", "behavior_executor", "__name:=log_executor",
                         "_behaviors_dir:=" + behaviors.path(), "_behavior:=Test.json", "_edit_log_file:=" + log});
  ros::NodeHandle handle;
  PluginNodeTypeRegistry registry;
  OperatorReplica alice(handle, "/log_executor", registry, "alice");
  ASSERT_TRUE(alice.waitForSync(20.0));
  auto& tree = alice.replica().tree();

  ASSERT_EQ(alice.setField(tree.findByName("One")->id(), "duration", "0.2"), "");
  ASSERT_TRUE(alice.waitForApplied(3.0).empty());
  std::string message;
  ASSERT_TRUE(alice.add(tree.root()->id(), -1, R"({"type": "Wait", "name": "Three", "duration": 0.1})", "", message))
      << message;
  // A stray operator's write is refused and leaves no line.
  OperatorReplica bob(handle, "/log_executor", registry, "bob");
  ASSERT_TRUE(bob.waitForSync(5.0));
  ASSERT_EQ(bob.setField(tree.findByName("Two")->id(), "duration", "9.0"), "");
  EXPECT_FALSE(bob.waitForApplied(3.0).empty());
  ASSERT_TRUE(spinUntil([&] { return tree.findByName("Three") != nullptr; }, 5.0));
  ASSERT_EQ(alice.setRootField(sync::RootField::AutomaticExecution, "true"), "");
  ASSERT_TRUE(alice.waitForApplied(3.0).empty());

  std::vector<std::string> problems;
  std::vector<EditLogEntry> entries;
  ASSERT_TRUE(spinUntil(
      [&] {
        problems.clear();
        entries = readEditLog(log, 0.0, problems);
        return !entries.empty() && entries.back().kind == "run";
      },
      10.0))
      << entries.size() << " entries";
  EXPECT_TRUE(problems.empty());
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].kind, "field");
  EXPECT_EQ(entries[0].operator_id, "alice");
  EXPECT_EQ(entries[0].node, "One");
  EXPECT_EQ(entries[0].field, "duration");
  EXPECT_EQ(entries[0].before, "0.5");
  EXPECT_EQ(entries[0].after, "0.2");
  EXPECT_EQ(entries[0].behavior, "Test.json");
  EXPECT_EQ(entries[1].kind, "add");
  EXPECT_EQ(entries[1].node, "Three");
  EXPECT_EQ(entries[2].kind, "control");
  EXPECT_EQ(entries[2].field, "automaticExecution");
  EXPECT_EQ(entries[2].after, "true");
  EXPECT_EQ(entries[3].outcome, "succeeded");
  for (const auto& entry : entries) EXPECT_NE(entry.operator_id, "bob");

  std::string report = run("rosrun behavior_core behavior_cli --executor /log_executor authoring-report --since 1h");
  EXPECT_NE(report.find("edits: 3"), std::string::npos) << report;
  EXPECT_NE(report.find("by kind: add=1 control=1 field=1"), std::string::npos) << report;
  EXPECT_NE(report.find("by operator: alice=3"), std::string::npos) << report;
  EXPECT_NE(report.find("automatic runs: 1 succeeded, 0 failed"), std::string::npos) << report;
  EXPECT_NE(report.find("first success after the first edit: "), std::string::npos) << report;
  EXPECT_EQ(report.find("none yet"), std::string::npos) << report;
  std::string none =
      run("rosrun behavior_core behavior_cli --executor /log_executor authoring-report --since 99999999999");
  EXPECT_NE(none.find("edits: 0"), std::string::npos) << none;
  std::string bad =
      run("rosrun behavior_core behavior_cli --executor /log_executor authoring-report --since yesterday");
  EXPECT_NE(bad.find("--since expects"), std::string::npos) << bad;
  std::filesystem::remove(log);
}
