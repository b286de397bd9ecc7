// A child that is a file root is saved as {"file": ...} and loaded recursively; a file referenced
// twice is one definition, edited once and saved once, and still executes in both places.
#include <gtest/gtest.h>

#include <behavior_core/behavior_files.h>
#include <behavior_core/behavior_tree.h>

#include "temp_behaviors_root.h"
#include "test_node_types.h"

using namespace behavior_core;

namespace {

const char* kShared = R"({
  "type": "Sequence",
  "name": "Grasp",
  "children": [
    {
      "type": "Reach",
      "name": "Reach handle",
      "executeAfter": "Previous",
      "x": 0.5,
      "yawDeg": 0.0,
      "trajectoryDuration": 1.0,
      "side": "left",
      "holdPoseInWorld": false,
      "retries": 0,
      "jointAnglesDeg": []
    }
  ]
}
)";

const char* kTop = R"({
  "type": "Sequence",
  "name": "Door",
  "children": [
    {
      "file": "door/Grasp.json"
    },
    {
      "type": "Sequence",
      "name": "Between",
      "children": [
        {
          "file": "door/Grasp.json"
        }
      ]
    }
  ]
}
)";

class FileReferences : public ::testing::Test {
 protected:
  void SetUp() override {
    test_support::registerTestTypes(registry);
    root.write("door/Grasp.json", kShared);
    root.write("Door.json", kTop);
  }
  StaticNodeTypeRegistry registry;
  test_support::TempBehaviorsRoot root;
};

}  // namespace

TEST_F(FileReferences, AReferencedFileIsLoadedOnceAndShared) {
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.loadRelative("Door.json");
  ASSERT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
  const auto& first = loaded.root->children()[0];
  const auto& second = loaded.root->children()[1]->children()[0];
  EXPECT_EQ(first.get(), second.get());
  EXPECT_EQ(first->filePath(), "door/Grasp.json");

  BehaviorTree tree(loaded.root);
  ASSERT_EQ(tree.leaves().size(), 2u);
  EXPECT_EQ(tree.leaves()[0]->leaf.index, 0);
  EXPECT_EQ(tree.leaves()[1]->leaf.index, 1);
  EXPECT_NE(tree.leaves()[0]->id(), tree.leaves()[1]->id());
}

TEST_F(FileReferences, EditingOneReferenceEditsBothAndSavesTheFileOnce) {
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.loadRelative("Door.json");
  ASSERT_TRUE(loaded.ok());
  BehaviorTree tree(loaded.root);
  auto* reach = static_cast<test_support::TestReach*>(&tree.leaves()[1]->definition());
  reach->x = 0.75;
  EXPECT_DOUBLE_EQ(static_cast<test_support::TestReach&>(tree.leaves()[0]->definition()).x, 0.75);

  ASSERT_TRUE(files.save(*loaded.root).empty());
  EXPECT_EQ(root.read("Door.json"), kTop);  // references stay references
  std::string grasp = root.read("door/Grasp.json");
  EXPECT_NE(grasp.find("\"x\": 0.75"), std::string::npos);
  EXPECT_EQ(grasp.find("\"x\": 0.5"), std::string::npos);
}

TEST_F(FileReferences, CyclesAreRefusedWithTheChain) {
  root.write("A.json", R"({"type": "Sequence", "name": "A", "children": [{"file": "B.json"}]})");
  root.write("B.json", R"({"type": "Sequence", "name": "B", "children": [{"file": "A.json"}]})");
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.loadRelative("A.json");
  EXPECT_FALSE(loaded.ok());
  ASSERT_EQ(loaded.problems.size(), 1u);
  EXPECT_NE(loaded.problems[0].message.find("file reference cycle: A.json -> B.json -> A.json"), std::string::npos)
      << loaded.problems[0].format();
}

TEST_F(FileReferences, MissingFilesAreNamedWhereTheyAreReferenced) {
  root.write("Top.json", R"({"type": "Sequence", "name": "Top", "children": [{"file": "nope/Gone.json"}]})");
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.loadRelative("Top.json");
  ASSERT_EQ(loaded.problems.size(), 1u);
  EXPECT_EQ(loaded.problems[0].node_path, "Top/#0");
  EXPECT_NE(loaded.problems[0].message.find("missing file 'nope/Gone.json'"), std::string::npos);
}

TEST_F(FileReferences, ReferencesOutsideTheRootAreRefused) {
  root.write("Top.json", R"({"type": "Sequence", "name": "Top", "children": [{"file": "../../etc/passwd"}]})");
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.loadRelative("Top.json");
  ASSERT_EQ(loaded.problems.size(), 1u);
  EXPECT_NE(loaded.problems[0].message.find("outside the behaviors root"), std::string::npos);
}
