// The panel's Qt models and generated editors against the example behavior, offscreen, no master.
#include <gtest/gtest.h>

#include <QApplication>
#include <QMimeData>
#include <QSignalSpy>

#include <set>

#include <nlohmann/json.hpp>

#include <behavior_core/behavior_files.h>
#include <behavior_core/behavior_tree.h>
#include <behavior_core/plugin_node_type_registry.h>

#include "rviz_behavior_panel/field_editor.h"
#include "rviz_behavior_panel/node_inspector.h"
#include "rviz_behavior_panel/subtree_json.h"
#include "rviz_behavior_panel/tree_item_model.h"
#include "rviz_behavior_panel/unsaved_changes.h"

using namespace behavior_core;
using namespace rviz_behavior_panel;

namespace {

class PanelModels : public ::testing::Test {
 protected:
  void SetUp() override {
    LoadResult loaded = BehaviorFiles(BEHAVIORS_DIR, registry).loadRelative("examples/DoorLike.json");
    ASSERT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
    tree.reset(loaded.root);
  }
  PluginNodeTypeRegistry registry;
  BehaviorTree tree;
};

TEST_F(PanelModels, RowsShowFileRootsByPathAndLeavesWithIndices) {
  TreeItemModel model;
  ASSERT_TRUE(model.refresh(tree, 0.0));
  EXPECT_EQ(model.rowCountTotal(), static_cast<int>(tree.nodes().size()));
  EXPECT_EQ(model.rowCount(), 1);
  EXPECT_EQ(model.cellText(tree.root()->id(), TreeItemModel::NameColumn), "examples/DoorLike.json");
  bool saw_nested_file = false;
  for (const NodeState* node : tree.nodes()) {
    if (node->definition().filePath() == "examples/door/LeverOpening.json") {
      saw_nested_file = true;
      EXPECT_EQ(model.cellText(node->id(), TreeItemModel::NameColumn), "examples/door/LeverOpening.json");
    }
  }
  EXPECT_TRUE(saw_nested_file);
  for (const NodeState* leaf : tree.leaves()) {
    EXPECT_EQ(model.cellText(leaf->id(), TreeItemModel::IndexColumn), QString::number(leaf->leaf.index));
    QModelIndex index = model.indexOfNode(leaf->id());
    ASSERT_TRUE(index.isValid());
    EXPECT_EQ(model.nodeIdAt(index), leaf->id());
    EXPECT_EQ(model.nodeIdAt(model.parent(index)), leaf->parent()->id());
  }
}

TEST_F(PanelModels, StatusChangesSignalOnlyChangedRowsAndLayoutChangesReset) {
  TreeItemModel model;
  model.refresh(tree, 0.0);
  QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
  QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
  NodeState* first = tree.leaves()[0];
  first->leaf.isExecuting = true;
  NodeState* second = tree.leaves()[1];
  second->leaf.isNextForExecution = true;
  second->setCanExecute(false, "waiting for 'Walk to door'");
  EXPECT_FALSE(model.refresh(tree, 1.0));
  EXPECT_EQ(changed.count(), 2);
  EXPECT_EQ(reset.count(), 0);
  EXPECT_EQ(model.cellText(first->id(), TreeItemModel::StatusColumn), "executing 0%");
  EXPECT_EQ(model.cellText(second->id(), TreeItemModel::StatusColumn), "cannot execute: waiting for 'Walk to door'");
  // Progress against the nominal duration (3 s for "Walk to door").
  model.refresh(tree, 2.5);
  EXPECT_EQ(model.cellText(first->id(), TreeItemModel::StatusColumn), "executing 50%");
  changed.clear();
  model.refresh(tree, 2.5);
  EXPECT_EQ(changed.count(), 0);  // nothing changed: nothing signalled

  tree.rootDefinition()->children().pop_back();
  tree.rebuild();
  EXPECT_TRUE(model.refresh(tree, 3.0));
  EXPECT_EQ(reset.count(), 1);
  EXPECT_EQ(model.rowCountTotal(), static_cast<int>(tree.nodes().size()));
}

TEST_F(PanelModels, DropsAskForAMoveAndChangeNothing) {
  TreeItemModel model;
  model.refresh(tree, 0.0);
  QSignalSpy moves(&model, &TreeItemModel::moveRequested);
  const NodeState* walk = tree.findByName("Walk to door");
  const NodeState* root = tree.root();
  QMimeData* data = model.mimeData({model.indexOfNode(walk->id())});
  ASSERT_NE(data, nullptr);
  EXPECT_FALSE(model.flags(model.indexOfNode(root->id())) & Qt::ItemIsDragEnabled);
  EXPECT_TRUE(model.flags(model.indexOfNode(root->id())) & Qt::ItemIsDropEnabled);
  EXPECT_FALSE(model.flags(model.indexOfNode(walk->id())) & Qt::ItemIsDropEnabled);
  // Dropped before the fourth child of its own parent: third once it is taken out.
  EXPECT_FALSE(model.dropMimeData(data, Qt::MoveAction, 3, 0, model.indexOfNode(root->id())));
  ASSERT_EQ(moves.count(), 1);
  EXPECT_EQ(moves[0][0].toUInt(), walk->id());
  EXPECT_EQ(moves[0][1].toUInt(), root->id());
  EXPECT_EQ(moves[0][2].toInt(), 2);
  // Onto another control node: last there.
  const NodeState* lever = nullptr;
  for (const NodeState* node : tree.nodes())
    if (node->definition().filePath() == "examples/door/LeverOpening.json") lever = node;
  model.dropMimeData(data, Qt::MoveAction, -1, 0, model.indexOfNode(lever->id()));
  ASSERT_EQ(moves.count(), 2);
  EXPECT_EQ(moves[1][1].toUInt(), lever->id());
  EXPECT_EQ(moves[1][2].toInt(), -1);
  EXPECT_EQ(model.rowCountTotal(), static_cast<int>(tree.nodes().size()));
  delete data;
}

TEST_F(PanelModels, UnsavedChangesMarkTheEditedFileOnly) {
  UnsavedChanges unsaved;
  unsaved.markSaved(tree);
  EXPECT_TRUE(unsaved.update(tree).empty());
  NodeState* lever_leaf = nullptr;
  for (NodeState* leaf : tree.leaves())
    if (leaf->parent()->definition().filePath() == "examples/door/LeverOpening.json") lever_leaf = leaf;
  ASSERT_NE(lever_leaf, nullptr);
  lever_leaf->definition().notes = "edited";
  tree.markDefinitionsChanged();
  auto dirty = unsaved.update(tree);
  ASSERT_EQ(dirty.size(), 1u);
  EXPECT_EQ(dirty[0]->filePath(), "examples/door/LeverOpening.json");
  TreeItemModel model;
  model.refresh(tree, 0.0, dirty);
  EXPECT_EQ(model.cellText(lever_leaf->parent()->id(), TreeItemModel::NameColumn), "examples/door/LeverOpening.json *");

  // Another load (a new root definition) is what is on disk again.
  LoadResult reloaded = BehaviorFiles(BEHAVIORS_DIR, registry).loadRelative("examples/DoorLike.json");
  ASSERT_TRUE(reloaded.ok());
  tree.reset(reloaded.root);
  EXPECT_TRUE(unsaved.update(tree).empty());
}

TEST_F(PanelModels, SubtreeJsonKeepsFileReferencesAndParsesBack) {
  std::string json = subtreeJson(*tree.rootDefinition());
  EXPECT_NE(json.find("{\"file\":\"examples/door/LeverOpening.json\"}"), std::string::npos) << json;
  LoadResult parsed = BehaviorFiles(BEHAVIORS_DIR, registry).parse(json, "copy");
  EXPECT_TRUE(parsed.ok()) << formatProblems(parsed.problems);
}

TEST_F(PanelModels, PastedCopiesGetFreshNamesAndTheirReferencesFollow) {
  const char* group = R"({"type":"Sequence","name":"Grasp","children":[
    {"type":"Wait","name":"Reach","executeAfter":"Previous","duration":1.0},
    {"type":"Wait","name":"Close","executeAfter":"Reach","duration":1.0},
    {"type":"Wait","name":"Lift","executeAfter":"Walk to door","duration":1.0}]})";
  std::set<std::string> names{"Grasp", "Reach", "Close", "Walk to door", "Reach copy"};
  std::string copy = renamedCopy(group, [&](const std::string& name) { return names.count(name) > 0; });
  nlohmann::json parsed = nlohmann::json::parse(copy);
  EXPECT_EQ(parsed["name"], "Grasp copy");
  EXPECT_EQ(parsed["children"][0]["name"], "Reach copy 2");
  EXPECT_EQ(parsed["children"][1]["name"], "Close copy");
  EXPECT_EQ(parsed["children"][1]["executeAfter"], "Reach copy 2");  // follows the copy
  EXPECT_EQ(parsed["children"][2]["name"], "Lift");                  // free: kept
  EXPECT_EQ(parsed["children"][2]["executeAfter"], "Walk to door");  // outside the copy: kept
}

TEST_F(PanelModels, InspectorGeneratesEditorsFromFieldDeclarations) {
  NodeInspector inspector;
  NodeState* walk = tree.findByName("Walk to door");
  ASSERT_NE(walk, nullptr);
  inspector.showNode(walk, tree);
  for (const auto& field : walk->definition().fields().all())
    EXPECT_NE(inspector.editor(field->name()), nullptr) << field->name();
  QSignalSpy edited(&inspector, &NodeInspector::fieldEdited);
  inspector.editor("duration")->enter("2.5");
  ASSERT_EQ(edited.count(), 1);
  EXPECT_EQ(edited[0][0].toUInt(), walk->id());
  EXPECT_EQ(edited[0][1].toString(), "duration");
  EXPECT_DOUBLE_EQ(std::stod(edited[0][2].toString().toStdString()), 2.5);
  // Entering the value shown again is no edit.
  inspector.editor("duration")->enter("2.5");
  EXPECT_EQ(edited.count(), 1);
  inspector.editor("executeAfter")->enter("\"Beginning\"");
  ASSERT_EQ(edited.count(), 2);
  EXPECT_EQ(edited[1][2].toString(), "\"Beginning\"");
}

TEST(FieldEditors, RecordListsAreEditedAsJsonArrays) {
  behavior_core::FieldSpec spec;
  spec.name = "footsteps";
  spec.kind = behavior_core::FieldKind::RecordList;
  std::unique_ptr<FieldEditor> editor(createFieldEditor(spec, nullptr));
  QSignalSpy committed(editor.get(), &FieldEditor::committed);
  editor->showValue(R"([{"side": "left", "x": 0.1}])");
  EXPECT_EQ(editor->valueJson(), R"([{"side":"left","x":0.1}])");
  editor->enter(R"([{"side": "right", "x": 0.2}])");
  ASSERT_EQ(committed.count(), 1);
  EXPECT_EQ(committed[0][1].toString(), R"([{"side":"right","x":0.2}])") << "an array, not a string holding one";
}

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication application(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
