// Undo and redo of each operator's own edits (edit_history.h), on trees written inline: field
// writes, add, remove, move and mirror, redo cleared by a new edit, refusals that change nothing,
// one history per operator, and an undo over another operator's later value.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <behavior_core/behavior_files.h>
#include <behavior_core/edit_history.h>
#include <behavior_core/mirror.h>
#include <behavior_core/tree_editor.h>

#include "temp_behaviors_root.h"
#include "test_node_types.h"

using namespace behavior_core;

namespace {

class SidedReach : public ActionDefinition {
 public:
  SidedReach() {
    fields().declare("side", &side).oneOf({"left", "right"}).mirrored(MirrorRule::SwapSides);
    fields().declare("x", &x, Unit::Meters);
  }
  std::string side = "left";
  double x = 0.0;
};

const char* kTree = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "SidedReach", "name": "Grasp left", "side": "left", "x": 0.5},
  {"type": "Sequence", "name": "Group", "children": [
    {"type": "SidedReach", "name": "Inner", "side": "left", "x": 0.0},
    {"type": "Jump", "name": "Again", "target": "Inner"}]},
  {"type": "SidedReach", "name": "Release", "side": "left", "x": 0.0}]})";

class EditHistoryTest : public ::testing::Test {
 protected:
  EditHistoryTest() {
    test_support::registerTestTypes(registry);
    registry.add<SidedReach, test_support::InstantExecutor>("SidedReach");
    LoadResult loaded = files.parse(kTree, "inline");
    EXPECT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
    tree.reset(loaded.root);
    hooks.field_written = [this](const NodeDefinition&, std::size_t) { ++fields_written; };
    hooks.removing = [this](NodeState&) { ++removals; };
  }
  NodeState* node(const std::string& name) { return tree.findByName(name); }
  NodeId id(const std::string& name) { return node(name) ? node(name)->id() : kInvalidNodeId; }
  std::string value(const std::string& name, const std::string& field) {
    nlohmann::ordered_json json;
    const auto& fields = node(name)->definition().fields();
    fields.all()[fields.indexOf(field)]->write(json);
    return json.dump();
  }
  std::string text() { return files.serialize(*tree.rootDefinition()); }
  // An operator's field write as the robot applies and records it.
  void write(const std::string& op, const std::string& name, const std::string& field, const std::string& json,
             double now) {
    const NodeId node_id = id(name);
    const std::string before = value(name, field);
    EditResult result = editor.setFields({{node_id, field, json}});
    ASSERT_TRUE(result.ok) << result.message;
    history.recordFieldWrite(op, {node_id, field, before, value(tree.find(node_id)->definition().name, field)}, now);
  }

  StaticNodeTypeRegistry registry;
  test_support::TempBehaviorsRoot root;
  BehaviorFiles files{root.path(), registry};
  BehaviorTree tree;
  TreeEditor editor{tree, files};
  EditHistory history{tree, editor};
  UndoHooks hooks;
  int fields_written = 0;
  int removals = 0;
};

}  // namespace

TEST_F(EditHistoryTest, AFieldWriteIsUndoneAndRedone) {
  write("alice", "Grasp left", "x", "0.2", 0.0);
  ASSERT_EQ(value("Grasp left", "x"), "0.2");
  UndoOutcome undone = history.undo("alice", hooks);
  ASSERT_TRUE(undone.ok) << undone.message;
  EXPECT_EQ(value("Grasp left", "x"), "0.5");
  EXPECT_EQ(undone.kind, "field");
  EXPECT_EQ(undone.node, "Grasp left");
  EXPECT_EQ(undone.field, "x");
  EXPECT_EQ(undone.before, "0.2");
  EXPECT_EQ(undone.after, "0.5");
  EXPECT_NE(undone.message.find("undid the write of 'x' on node"), std::string::npos) << undone.message;
  EXPECT_NE(undone.message.find("x 0.2 -> 0.5"), std::string::npos) << undone.message;
  EXPECT_EQ(fields_written, 1);  // the sync is told, so replicas adopt it as a new write

  UndoOutcome redone = history.redo("alice", hooks);
  ASSERT_TRUE(redone.ok) << redone.message;
  EXPECT_EQ(value("Grasp left", "x"), "0.2");
  EXPECT_EQ(redone.message.rfind("redid ", 0), 0u) << redone.message;
  UndoOutcome nothing = history.redo("alice", hooks);
  EXPECT_FALSE(nothing.ok);
  EXPECT_EQ(nothing.message, "nothing to redo for operator 'alice'");
  EXPECT_EQ(value("Grasp left", "x"), "0.2");
}

TEST_F(EditHistoryTest, ANewEditClearsTheRedoSteps) {
  write("alice", "Grasp left", "x", "0.2", 0.0);
  ASSERT_TRUE(history.undo("alice", hooks).ok);
  EXPECT_EQ(history.redoSteps("alice"), 1u);
  write("alice", "Release", "x", "0.3", 10.0);
  EXPECT_EQ(history.redoSteps("alice"), 0u);
  EXPECT_FALSE(history.redo("alice", hooks).ok);
  EXPECT_EQ(value("Grasp left", "x"), "0.5");
}

TEST_F(EditHistoryTest, WritesToOneNodeWithinASecondAreOneStep) {
  // A gizmo drag: x three times and side once, 0.2 s apart, then a later edit of the same node.
  write("alice", "Release", "x", "0.1", 0.0);
  write("alice", "Release", "x", "0.2", 0.2);
  write("alice", "Release", "side", "\"right\"", 0.4);
  write("alice", "Release", "x", "0.3", 0.6);
  write("alice", "Release", "x", "0.4", 5.0);
  EXPECT_EQ(history.undoSteps("alice"), 2u);
  ASSERT_TRUE(history.undo("alice", hooks).ok);
  EXPECT_EQ(value("Release", "x"), "0.3");
  UndoOutcome drag = history.undo("alice", hooks);
  ASSERT_TRUE(drag.ok) << drag.message;
  EXPECT_EQ(value("Release", "x"), "0.0");
  EXPECT_EQ(value("Release", "side"), "\"left\"");
  EXPECT_NE(drag.message.find("2 fields restored"), std::string::npos) << drag.message;
}

TEST_F(EditHistoryTest, AnAddIsUndoneAndRedoneAndLaterStepsFollowItsNewId) {
  EditResult added =
      editor.add(id("Group"), 1, R"({"type": "SidedReach", "name": "Added", "side": "left", "x": 0.0})", "");
  ASSERT_TRUE(added.ok) << added.message;
  history.recordAdd("alice", added.node_id);
  write("alice", "Added", "x", "0.7", 0.0);
  ASSERT_TRUE(history.undo("alice", hooks).ok);  // the write
  UndoOutcome undone = history.undo("alice", hooks);
  ASSERT_TRUE(undone.ok) << undone.message;
  EXPECT_EQ(node("Added"), nullptr);
  EXPECT_EQ(removals, 1);  // the executor halts what leaves the tree
  EXPECT_EQ(undone.kind, "add");

  UndoOutcome redone = history.redo("alice", hooks);
  ASSERT_TRUE(redone.ok) << redone.message;
  ASSERT_NE(node("Added"), nullptr);
  EXPECT_EQ(node("Added")->parent(), node("Group"));
  EXPECT_EQ(node("Group")->children()[1].get(), node("Added"));
  EXPECT_NE(id("Added"), added.node_id);  // ids are never reused
  EXPECT_EQ(redone.node_id, id("Added"));
  // The write's step now names the new node.
  UndoOutcome write_again = history.redo("alice", hooks);
  ASSERT_TRUE(write_again.ok) << write_again.message;
  EXPECT_EQ(value("Added", "x"), "0.7");
}

TEST_F(EditHistoryTest, ARemovedSubtreeComesBackWhereItWasAndGoesAgainOnRedo) {
  const std::string before = text();
  NodePlace was = history.placeOf(id("Group"));
  const NodeId group = id("Group");
  ASSERT_TRUE(editor.remove(group).ok);
  history.recordRemove("alice", group, was);
  ASSERT_EQ(node("Inner"), nullptr);

  UndoOutcome undone = history.undo("alice", hooks);
  ASSERT_TRUE(undone.ok) << undone.message;
  EXPECT_EQ(text(), before);
  EXPECT_EQ(node("Root")->children()[1].get(), node("Group"));
  EXPECT_NE(undone.message.find("put back as node"), std::string::npos) << undone.message;
  EXPECT_EQ(undone.node_id, id("Group"));

  UndoOutcome redone = history.redo("alice", hooks);
  ASSERT_TRUE(redone.ok) << redone.message;
  EXPECT_EQ(node("Group"), nullptr);
  EXPECT_EQ(node("Inner"), nullptr);
}

TEST_F(EditHistoryTest, AMoveGoesBackToItsOldParentAndPosition) {
  const std::string before = text();
  NodePlace was = history.placeOf(id("Release"));
  ASSERT_TRUE(editor.move(id("Release"), id("Group"), 0).ok);
  history.recordMove("alice", id("Release"), was);
  ASSERT_EQ(node("Release")->parent(), node("Group"));
  UndoOutcome undone = history.undo("alice", hooks);
  ASSERT_TRUE(undone.ok) << undone.message;
  EXPECT_EQ(text(), before);
  EXPECT_EQ(node("Root")->children()[2].get(), node("Release"));
  ASSERT_TRUE(history.redo("alice", hooks).ok);
  EXPECT_EQ(node("Group")->children()[0].get(), node("Release"));
}

TEST_F(EditHistoryTest, AMirrorIsUndoneFieldByFieldAndRedone) {
  const std::string before = text();
  MirrorEditResult mirrored = editor.mirror(id("Group"), MirrorTable{});
  ASSERT_TRUE(mirrored.edit.ok) << mirrored.edit.message;
  history.recordMirror("alice", id("Group"), mirrored);
  ASSERT_EQ(value("Inner", "side"), "\"right\"");
  const std::string after = text();
  UndoOutcome undone = history.undo("alice", hooks);
  ASSERT_TRUE(undone.ok) << undone.message;
  EXPECT_EQ(text(), before);
  EXPECT_EQ(undone.kind, "mirror");
  EXPECT_EQ(fields_written, static_cast<int>(mirrored.changed_fields.size()));
  ASSERT_TRUE(history.redo("alice", hooks).ok);
  EXPECT_EQ(text(), after);
}

TEST_F(EditHistoryTest, AnUndoWhoseNodeIsGoneIsRefusedChangesNothingAndIsDropped) {
  write("alice", "Inner", "x", "0.9", 0.0);
  write("alice", "Release", "x", "0.1", 5.0);
  // bob removes the group alice edited.
  const NodeId group = id("Group");
  NodePlace was = history.placeOf(group);
  ASSERT_TRUE(editor.remove(group).ok);
  history.recordRemove("bob", group, was);
  ASSERT_TRUE(history.undo("alice", hooks).ok);  // Release's write still applies
  const std::string before = text();
  UndoOutcome refused = history.undo("alice", hooks);
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.message.find("cannot undo the write of 'x' on node"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("'Inner'"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("is no longer in the tree"), std::string::npos) << refused.message;
  EXPECT_EQ(text(), before);
  EXPECT_EQ(history.undoSteps("alice"), 0u);
  EXPECT_EQ(history.undo("alice", hooks).message, "nothing to undo for operator 'alice'");
}

TEST_F(EditHistoryTest, AnUndoThatWouldLeaveAReferenceDanglingIsRefusedAndChangesNothing) {
  write("alice", "Release", "name", "\"Let go\"", 0.0);
  write("bob", "Again", "target", "\"Let go\"", 5.0);
  const std::string before = text();
  UndoOutcome refused = history.undo("alice", hooks);
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.message.find("dangling reference"), std::string::npos) << refused.message;
  EXPECT_EQ(text(), before);
  EXPECT_EQ(fields_written, 0);
}

TEST_F(EditHistoryTest, EachOperatorUndoesOnlyTheirOwnEdits) {
  write("alice", "Grasp left", "x", "0.2", 0.0);
  write("bob", "Release", "x", "0.3", 0.5);
  UndoOutcome undone = history.undo("alice", hooks);
  ASSERT_TRUE(undone.ok) << undone.message;
  EXPECT_EQ(value("Grasp left", "x"), "0.5");
  EXPECT_EQ(value("Release", "x"), "0.3");
  EXPECT_EQ(history.undoSteps("bob"), 1u);
  EXPECT_FALSE(history.undo("carol", hooks).ok);
  ASSERT_TRUE(history.undo("bob", hooks).ok);
  EXPECT_EQ(value("Release", "x"), "0.0");
}

TEST_F(EditHistoryTest, AnUndoOverAnotherOperatorsLaterValueAppliesAndSaysWhoseItOverwrote) {
  write("alice", "Grasp left", "x", "0.2", 0.0);
  write("bob", "Grasp left", "x", "0.9", 1.0);
  UndoOutcome undone = history.undo("alice", hooks);
  ASSERT_TRUE(undone.ok) << undone.message;
  EXPECT_EQ(value("Grasp left", "x"), "0.5");
  EXPECT_NE(undone.message.find("it overwrote 'bob's later value of 'x' (0.9)"), std::string::npos) << undone.message;
  EXPECT_EQ(undone.before, "0.9");
}

TEST_F(EditHistoryTest, ClearEndsEveryHistory) {
  write("alice", "Grasp left", "x", "0.2", 0.0);
  write("bob", "Release", "x", "0.3", 0.0);
  history.clear();
  EXPECT_FALSE(history.undo("alice", hooks).ok);
  EXPECT_FALSE(history.undo("bob", hooks).ok);
  EXPECT_EQ(value("Grasp left", "x"), "0.2");
}
