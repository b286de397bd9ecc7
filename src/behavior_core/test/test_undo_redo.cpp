// Undo and redo on a real master: behavior_cli edits a real executor's tree, undoes and redoes its
// own edits (fields, add, remove, move); the robot's tree (seen by a replica that only watches) and
// its edit log show each step; a stray operator without the lease is refused and changes nothing;
// an undo over another operator's later value applies and names them; a node someone else removed
// is refused; a reload ends the history.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include <behavior_msgs/UndoEdit.h>

#include <behavior_core/definition_fields.h>
#include <behavior_core/edit_log.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>

#include "ros_test_support.h"
#include "tree_fingerprint.h"

using namespace behavior_core;
using namespace behavior_core::test_support;

namespace {

const char* kBehavior = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Wait", "name": "One", "duration": 0.5},
  {"type": "Wait", "name": "Two", "duration": 0.1},
  {"type": "Sequence", "name": "Group", "children": [
    {"type": "Wait", "name": "Inner", "duration": 0.4}]}]})";
const char* kExecutor = "/undo_executor";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class UndoRedo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    behaviors = new TestBehaviors(kBehavior);
    log = behaviors->path() + "/../undo_log_" + std::to_string(::getpid()) + ".jsonl";
    std::filesystem::remove(log);
    executor =
        new ChildProcess({"rosrun", "behavior_core", "behavior_executor", std::string("__name:=") + (kExecutor + 1),
                          "_behaviors_dir:=" + behaviors->path(), "_behavior:=Test.json", "_edit_log_file:=" + log});
  }
  static void TearDownTestSuite() {
    delete executor;
    delete behaviors;
    std::filesystem::remove(log);
  }
  void SetUp() override { ASSERT_TRUE(watcher.waitForSync(20.0)) << "no tree from the executor"; }

  // behavior_cli as operator_id: its exit status, its stdout and stderr in output.
  int cli(const std::string& operator_id, const std::string& command, std::string& output) {
    return runCommand("rosrun behavior_core behavior_cli --executor " + std::string(kExecutor) + " --operator " +
                          operator_id + " " + command,
                      output);
  }
  BehaviorTree& tree() { return watcher.replica().tree(); }
  const NodeState* node(const std::string& name) { return tree().findByName(name); }
  double duration(const std::string& name) {
    const NodeState* found = node(name);
    return found ? nlohmann::json::parse(fieldsToJson(found->definition())).value("duration", -1.0) : -1.0;
  }
  // Waits until the robot's tree (as the watcher sees it) satisfies done.
  bool robot(const std::function<bool()>& done) { return spinUntil(done, 5.0); }
  std::vector<EditLogEntry> logged() {
    std::vector<std::string> problems;
    return readEditLog(log, 0.0, problems);
  }

  static inline TestBehaviors* behaviors = nullptr;
  static inline ChildProcess* executor = nullptr;
  static inline std::string log;
  ros::NodeHandle handle;
  PluginNodeTypeRegistry registry;
  OperatorReplica watcher{handle, kExecutor, registry, "watcher"};  // never edits
  std::string out;
};

}  // namespace

TEST_F(UndoRedo, TheCliUndoesAndRedoesItsOwnFieldAndStructuralEdits) {
  ASSERT_EQ(cli("alice", "set One duration 0.2", out), 0) << out;
  ASSERT_TRUE(robot([&] { return duration("One") == 0.2; }));
  ASSERT_EQ(cli("alice", "undo", out), 0) << out;
  EXPECT_TRUE(contains(out, "undid the write of 'duration' on node")) << out;
  EXPECT_TRUE(contains(out, "duration 0.2 -> 0.5")) << out;
  ASSERT_TRUE(robot([&] { return duration("One") == 0.5; })) << duration("One");
  ASSERT_EQ(cli("alice", "redo", out), 0) << out;
  EXPECT_TRUE(contains(out, "redid the write of 'duration'")) << out;
  ASSERT_TRUE(robot([&] { return duration("One") == 0.2; })) << duration("One");

  // The edit log has the undo and the redo, as alice's, with the values.
  std::vector<EditLogEntry> entries = logged();
  ASSERT_GE(entries.size(), 3u);
  const EditLogEntry& undo = entries[entries.size() - 2];
  EXPECT_EQ(undo.kind, "undo");
  EXPECT_EQ(undo.undoes, "field");
  EXPECT_EQ(undo.operator_id, "alice");
  EXPECT_EQ(undo.node, "One");
  EXPECT_EQ(undo.field, "duration");
  EXPECT_EQ(undo.before, "0.2");
  EXPECT_EQ(undo.after, "0.5");
  EXPECT_EQ(entries.back().kind, "redo");
  EXPECT_EQ(entries.back().after, "0.2");

  // Add, then undo and redo it.
  ASSERT_EQ(cli("alice", R"(add Root -1 '{"type": "Wait", "name": "Three", "duration": 0.1}')", out), 0) << out;
  ASSERT_TRUE(robot([&] { return node("Three") != nullptr; }));
  ASSERT_EQ(cli("alice", "undo", out), 0) << out;
  EXPECT_TRUE(contains(out, "undid the add of")) << out;
  ASSERT_TRUE(robot([&] { return node("Three") == nullptr; }));
  ASSERT_EQ(cli("alice", "redo", out), 0) << out;
  ASSERT_TRUE(
      robot([&] { return node("Three") != nullptr && tree().root()->children().back().get() == node("Three"); }));

  // Remove a subtree: undo puts it back where it was, children and all.
  ASSERT_EQ(cli("alice", "remove Group", out), 0) << out;
  ASSERT_TRUE(robot([&] { return node("Inner") == nullptr; }));
  ASSERT_EQ(cli("alice", "undo", out), 0) << out;
  EXPECT_TRUE(contains(out, "put back as node")) << out;
  ASSERT_TRUE(robot([&] { return node("Inner") != nullptr && node("Inner")->parent() == node("Group"); }));
  EXPECT_EQ(tree().root()->children()[2].get(), node("Group"));
  EXPECT_EQ(duration("Inner"), 0.4);

  // Move, then undo: back to its old parent and position.
  ASSERT_EQ(cli("alice", "move Two Group 0", out), 0) << out;
  ASSERT_TRUE(robot([&] { return node("Two") && node("Two")->parent() == node("Group"); }));
  ASSERT_EQ(cli("alice", "undo", out), 0) << out;
  ASSERT_TRUE(robot([&] { return node("Two") && node("Two")->parent() == tree().root(); }));
  EXPECT_EQ(tree().root()->children()[1].get(), node("Two"));

  // Nothing left to redo after a new edit.
  ASSERT_EQ(cli("alice", "set Two duration 0.15", out), 0) << out;
  EXPECT_EQ(cli("alice", "redo", out), 1) << out;
  EXPECT_TRUE(contains(out, "nothing to redo for operator 'alice'")) << out;
}

TEST_F(UndoRedo, AStrayOperatorWithoutTheLeaseIsRefusedAndChangesNothing) {
  ASSERT_EQ(cli("alice", "set Two duration 0.25", out), 0) << out;
  ASSERT_TRUE(robot([&] { return duration("Two") == 0.25; }));
  const std::string before = fingerprint(tree());
  const std::size_t lines = logged().size();
  // The CLI asks for the lease first and stops there.
  EXPECT_EQ(cli("mallory", "undo", out), 1) << out;
  EXPECT_TRUE(contains(out, "held by 'alice'")) << out;
  // A client that calls ~undo without the lease is refused by the executor itself.
  behavior_msgs::UndoEdit call;
  call.request.operator_id = "mallory";
  ASSERT_TRUE(ros::service::call(std::string(kExecutor) + "/undo", call));
  EXPECT_FALSE(call.response.success);
  EXPECT_TRUE(contains(call.response.message, "undo refused: the authority lease is held by 'alice'"))
      << call.response.message;
  call.request.operator_id = "alice";  // alice's own history is still there
  call.request.redo = true;
  ASSERT_TRUE(ros::service::call(std::string(kExecutor) + "/undo", call));
  EXPECT_TRUE(contains(call.response.message, "nothing to redo")) << call.response.message;
  spinUntil([] { return false; }, 0.3);
  EXPECT_EQ(fingerprint(tree()), before);
  EXPECT_EQ(logged().size(), lines);
}

TEST_F(UndoRedo, AnUndoOverAnotherOperatorsLaterValueAppliesAndNamesThem) {
  ASSERT_EQ(cli("alice", "set Inner duration 0.6", out), 0) << out;
  ASSERT_TRUE(robot([&] { return duration("Inner") == 0.6; }));
  ASSERT_EQ(cli("bob", "authority take-over alice asked for help", out), 0) << out;
  ASSERT_EQ(cli("bob", "set Inner duration 0.9", out), 0) << out;
  ASSERT_TRUE(robot([&] { return duration("Inner") == 0.9; }));
  ASSERT_EQ(cli("alice", "authority take-over back to me", out), 0) << out;
  ASSERT_EQ(cli("alice", "undo", out), 0) << out;
  EXPECT_TRUE(contains(out, "it overwrote 'bob's later value of 'duration' (0.9)")) << out;
  ASSERT_TRUE(robot([&] { return duration("Inner") == 0.4; })) << duration("Inner");
}

TEST_F(UndoRedo, AnUndoWhoseNodeSomeoneRemovedIsRefusedAndAReloadEndsTheHistory) {
  ASSERT_EQ(cli("alice", "authority take-over test", out), 0) << out;
  ASSERT_EQ(cli("alice", "set Inner duration 0.7", out), 0) << out;
  ASSERT_TRUE(robot([&] { return duration("Inner") == 0.7; }));
  ASSERT_EQ(cli("bob", "authority take-over my turn", out), 0) << out;
  ASSERT_EQ(cli("bob", "remove Group", out), 0) << out;
  ASSERT_TRUE(robot([&] { return node("Group") == nullptr; }));
  ASSERT_EQ(cli("alice", "authority take-over back to me", out), 0) << out;
  const std::string before = fingerprint(tree());
  EXPECT_EQ(cli("alice", "undo", out), 1) << out;
  EXPECT_TRUE(contains(out, "cannot undo the write of 'duration' on node")) << out;
  EXPECT_TRUE(contains(out, "'Inner'")) << out;
  EXPECT_TRUE(contains(out, "is no longer in the tree")) << out;
  spinUntil([] { return false; }, 0.3);
  EXPECT_EQ(fingerprint(tree()), before);

  // bob's own undo brings the group back; after a reload nobody has anything to undo.
  ASSERT_EQ(cli("bob", "authority take-over undo mine", out), 0) << out;
  ASSERT_EQ(cli("bob", "undo", out), 0) << out;
  ASSERT_TRUE(robot([&] { return node("Inner") != nullptr; }));
  ASSERT_EQ(cli("bob", "load Test.json", out), 0) << out;
  EXPECT_EQ(cli("bob", "undo", out), 1) << out;
  EXPECT_TRUE(contains(out, "nothing to undo for operator 'bob'")) << out;
}
