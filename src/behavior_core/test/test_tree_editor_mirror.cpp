// Mirroring through the tree editor, beside add, remove and move: checked the same way, refused
// with every field as it was when it would leave a reference dangling.
#include <gtest/gtest.h>

#include <behavior_core/behavior_files.h>
#include <behavior_core/mirror.h>
#include <behavior_core/tree_editor.h>

#include "temp_behaviors_root.h"
#include "test_node_types.h"

using namespace behavior_core;

namespace {

class SidedReach : public ActionDefinition {
 public:
  SidedReach() { fields().declare("side", &side).oneOf({"left", "right"}).mirrored(MirrorRule::SwapSides); }
  std::string side = "left";
};

class TreeEditorMirror : public ::testing::Test {
 protected:
  TreeEditorMirror() {
    test_support::registerTestTypes(registry);
    registry.add<SidedReach, test_support::InstantExecutor>("SidedReach");
  }
  void load(const std::string& text) {
    LoadResult loaded = files.parse(text, "inline");
    ASSERT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
    tree.reset(loaded.root);
  }
  NodeId idOf(const std::string& name) { return tree.findByName(name)->id(); }

  StaticNodeTypeRegistry registry;
  test_support::TempBehaviorsRoot root;
  BehaviorFiles files{root.path(), registry};
  BehaviorTree tree;
  TreeEditor editor{tree, files};
};

// "Release" outside the mirrored subtree waits for "Grasp left": mirroring only the subtree would
// rename its target.
const char* kTree = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Sequence", "name": "Left side", "children": [
    {"type": "SidedReach", "name": "Grasp left", "side": "left"},
    {"type": "SidedReach", "name": "Pull", "executeAfter": "Grasp left", "side": "left"}]},
  {"type": "SidedReach", "name": "Release", "executeAfter": "Grasp left", "side": "left"}]})";

}  // namespace

TEST_F(TreeEditorMirror, MirrorsTheSubtreeAndReportsEveryChangedField) {
  load(kTree);
  MirrorEditResult result = editor.mirror(idOf("Root"), MirrorTable{});
  ASSERT_TRUE(result.edit.ok) << result.edit.message;
  EXPECT_EQ(result.mirrored_nodes, 5u);
  // Grasp: name and side; Pull: executeAfter and side; Release: executeAfter and side; the sequence's name.
  EXPECT_EQ(result.changed_fields.size(), 7u);
  EXPECT_EQ(result.edit.message, "mirrored 7 fields in 5 nodes");
  ASSERT_NE(tree.findByName("Grasp right"), nullptr);
  EXPECT_EQ(tree.findByName("Release")->definition().executeAfter, "Grasp right");
}

TEST_F(TreeEditorMirror, AMirrorThatWouldLeaveAReferenceDanglingIsRefusedAndChangesNothing) {
  load(kTree);
  const std::string before = files.serialize(*tree.rootDefinition());
  MirrorEditResult result = editor.mirror(idOf("Left side"), MirrorTable{});
  EXPECT_FALSE(result.edit.ok);
  EXPECT_NE(result.edit.message.find("mirroring would leave a dangling reference"), std::string::npos)
      << result.edit.message;
  EXPECT_NE(result.edit.message.find("Grasp left"), std::string::npos) << result.edit.message;
  EXPECT_TRUE(result.changed_fields.empty());
  EXPECT_EQ(files.serialize(*tree.rootDefinition()), before);
}

TEST_F(TreeEditorMirror, AnUnknownNodeIsRefused) {
  load(kTree);
  MirrorEditResult result = editor.mirror(9999, MirrorTable{});
  EXPECT_FALSE(result.edit.ok);
  EXPECT_EQ(result.edit.message, "no node with id 9999");
}
