// Node ids are unique and stable for the life of a tree, through edits and shared definitions.
#include <gtest/gtest.h>

#include <set>

#include <behavior_core/behavior_tree.h>

#include "test_node_types.h"

using namespace behavior_core;

namespace {

std::shared_ptr<NodeDefinition> reach(const std::string& name) {
  auto node = std::make_shared<test_support::TestReach>();
  node->name = name;
  return node;
}

std::shared_ptr<NodeDefinition> sequence(const std::string& name, std::vector<NodeDefinition::Ptr> children) {
  auto node = std::make_shared<test_support::TestSequence>();
  node->name = name;
  node->children() = std::move(children);
  return node;
}

}  // namespace

TEST(BehaviorTreeIds, LeavesAreNumberedDepthFirst) {
  BehaviorTree tree(sequence("root", {reach("a"), sequence("s", {reach("b"), reach("c")}), reach("d")}));
  ASSERT_EQ(tree.leaves().size(), 4u);
  std::vector<std::string> names;
  for (NodeState* leaf : tree.leaves()) names.push_back(leaf->definition().name);
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b", "c", "d"}));
  for (int i = 0; i < 4; ++i) EXPECT_EQ(tree.leaves()[i]->leaf.index, i);
  EXPECT_EQ(tree.nodes().size(), 6u);
}

TEST(BehaviorTreeIds, IdsSurviveEditsAndAreNeverReused) {
  auto b = reach("b");
  auto inner = sequence("s", {b});
  auto root = sequence("root", {reach("a"), inner});
  BehaviorTree tree(root);
  NodeId a_id = tree.findByName("a")->id();
  NodeId b_id = tree.findByName("b")->id();

  root->children().push_back(reach("c"));  // add
  tree.rebuild();
  EXPECT_EQ(tree.findByName("a")->id(), a_id);
  EXPECT_EQ(tree.findByName("b")->id(), b_id);
  NodeId c_id = tree.findByName("c")->id();

  inner->children().clear();  // move b from s to the root
  root->children().insert(root->children().begin(), b);
  tree.rebuild();
  EXPECT_EQ(tree.findByName("b")->id(), b_id);
  EXPECT_EQ(tree.leaves()[0]->id(), b_id);

  root->children().pop_back();  // remove c, add d: d gets a fresh id
  root->children().push_back(reach("d"));
  tree.rebuild();
  EXPECT_EQ(tree.findByName("c"), nullptr);
  EXPECT_EQ(tree.find(c_id), nullptr);
  EXPECT_GT(tree.findByName("d")->id(), c_id);
}

TEST(BehaviorTreeIds, ASharedDefinitionHasOneStatePerPlace) {
  auto shared = sequence("shared", {reach("x")});
  shared->setFilePath("shared.json");
  BehaviorTree tree(sequence("root", {shared, reach("between"), shared}));
  ASSERT_EQ(tree.leaves().size(), 3u);
  NodeState* first = tree.leaves()[0];
  NodeState* second = tree.leaves()[2];
  EXPECT_EQ(&first->definition(), &second->definition());
  EXPECT_NE(first->id(), second->id());
  std::set<NodeId> ids;
  for (NodeState* node : tree.nodes()) ids.insert(node->id());
  EXPECT_EQ(ids.size(), tree.nodes().size());

  NodeId first_id = first->id(), second_id = second->id();
  tree.rebuild();
  EXPECT_EQ(tree.leaves()[0]->id(), first_id);
  EXPECT_EQ(tree.leaves()[2]->id(), second_id);
}

TEST(BehaviorTreeIds, ResetKeepsCountingIds) {
  BehaviorTree tree(sequence("root", {reach("a")}));
  NodeId before = tree.nextFreeId();
  tree.reset(sequence("other", {reach("b")}));
  EXPECT_GE(tree.root()->id(), before);
}

TEST(BehaviorTreeIds, LogRingKeepsTheMostRecentMessages) {
  LogRing ring;
  for (int i = 0; i < 20; ++i) ring.push(i, LogLevel::Info, "m" + std::to_string(i));
  auto entries = ring.entries();
  ASSERT_EQ(entries.size(), LogRing::kCapacity);
  EXPECT_EQ(entries.front().text, "m12");
  EXPECT_EQ(entries.back().text, "m19");
}

#include <behavior_core/behavior_files.h>
#include <behavior_core/tree_editor.h>

#include "temp_behaviors_root.h"

TEST(BehaviorTreeIds, ARefusedEditKeepsEveryId) {
  StaticNodeTypeRegistry registry;
  test_support::registerTestTypes(registry);
  test_support::TempBehaviorsRoot root;
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.parse(R"({"type": "Sequence", "name": "Root", "children": [
      {"type": "Reach", "name": "A", "x": 0.1, "yawDeg": 0.0, "trajectoryDuration": 1.0, "side": "left"},
      {"type": "Jump", "name": "Again", "target": "A"}]})",
                                  "inline");
  ASSERT_TRUE(loaded.ok());
  BehaviorTree tree(loaded.root);
  TreeEditor editor(tree, files);
  NodeId a = tree.findByName("A")->id();
  auto revision = tree.revision();
  EditResult refused = editor.remove(a);
  EXPECT_FALSE(refused.ok);
  EXPECT_EQ(refused.message, "the edit would leave Root/Again: field 'target': no node named 'A'");
  EXPECT_EQ(tree.findByName("A")->id(), a);
  EXPECT_EQ(tree.revision(), revision);
  EXPECT_EQ(tree.root()->definition().children().size(), 2u);
}
