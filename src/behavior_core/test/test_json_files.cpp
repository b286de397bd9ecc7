// Behavior files: stable key order, rounding, unknown fields kept, byte-identical round trips,
// atomic saves inside the behaviors root.
#include <gtest/gtest.h>

#include <behavior_core/behavior_files.h>

#include "temp_behaviors_root.h"
#include "test_node_types.h"

using namespace behavior_core;

namespace {

const char* kCanonical = R"({
  "type": "Sequence",
  "name": "Root",
  "notes": "A note.",
  "children": [
    {
      "type": "Reach",
      "name": "Reach handle",
      "executeAfter": "Previous",
      "x": 0.135,
      "yawDeg": -12.35,
      "trajectoryDuration": 2.0,
      "side": "right",
      "holdPoseInWorld": true,
      "retries": 2,
      "jointAnglesDeg": [
        1.5,
        -90.0
      ],
      "futureField": {
        "nested": [
          1,
          2
        ]
      }
    },
    {
      "type": "Fallback",
      "name": "Try",
      "children": []
    }
  ]
}
)";

class JsonFiles : public ::testing::Test {
 protected:
  void SetUp() override { test_support::registerTestTypes(registry); }
  StaticNodeTypeRegistry registry;
  test_support::TempBehaviorsRoot root;
};

}  // namespace

TEST_F(JsonFiles, RoundTripIsByteIdentical) {
  root.write("a/Root.json", kCanonical);
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.loadRelative("a/Root.json");
  ASSERT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
  EXPECT_EQ(loaded.root->filePath(), "a/Root.json");
  EXPECT_EQ(files.serialize(*loaded.root), kCanonical);

  std::filesystem::remove(root.path() / "a/Root.json");
  ASSERT_TRUE(files.save(*loaded.root).empty());
  EXPECT_EQ(root.read("a/Root.json"), kCanonical);
}

TEST_F(JsonFiles, UnknownFieldsAreKeptAndWrittenBack) {
  root.write("Root.json", kCanonical);
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.loadRelative("Root.json");
  ASSERT_TRUE(loaded.ok());
  const auto& unknown = loaded.root->children()[0]->unknownFields();
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0].first, "futureField");
  EXPECT_NE(files.serialize(*loaded.root).find("\"futureField\""), std::string::npos);
}

TEST_F(JsonFiles, WritesInAStableOrderWithRoundedValuesAndNoEmptyNotes) {
  auto sequence = registry.createDefinition("Sequence");
  sequence->name = "S";
  auto reach_definition = registry.createDefinition("Reach");
  auto* reach = static_cast<test_support::TestReach*>(reach_definition.get());
  reach->name = "R";
  reach->x = 1.23456;
  reach->yaw_deg = 45.678901;
  sequence->children().push_back(std::move(reach_definition));
  BehaviorFiles files(root.path(), registry);
  std::string text = files.serialize(*sequence);
  EXPECT_EQ(text.find("notes"), std::string::npos);
  EXPECT_NE(text.find("\"x\": 1.235"), std::string::npos);
  EXPECT_NE(text.find("\"yawDeg\": 45.68"), std::string::npos);
  EXPECT_LT(text.find("\"type\""), text.find("\"name\""));
  EXPECT_LT(text.find("\"name\": \"R\""), text.find("\"executeAfter\""));
  EXPECT_LT(text.find("\"executeAfter\""), text.find("\"x\""));
  EXPECT_LT(text.find("\"name\": \"S\""), text.find("\"children\""));
}

TEST_F(JsonFiles, SaveIsAtomicAndLeavesNoTemporaryFiles) {
  root.write("Root.json", kCanonical);
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.loadRelative("Root.json");
  ASSERT_TRUE(loaded.ok());
  loaded.root->name = "Renamed";
  ASSERT_TRUE(files.save(*loaded.root).empty());
  EXPECT_NE(root.read("Root.json").find("\"Renamed\""), std::string::npos);
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
}

TEST_F(JsonFiles, SaveRefusesPathsOutsideTheRootAndWritesNothing) {
  root.write("Root.json", kCanonical);
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.loadRelative("Root.json");
  ASSERT_TRUE(loaded.ok());
  loaded.root->name = "Changed";
  auto escaping = registry.createDefinition("Sequence");
  escaping->name = "Escape";
  escaping->setFilePath("../escaped.json");
  loaded.root->children().push_back(std::move(escaping));

  auto problems = files.save(*loaded.root);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].message.find("outside the behaviors root"), std::string::npos) << problems[0].format();
  EXPECT_FALSE(std::filesystem::exists(root.path().parent_path() / "escaped.json"));
  EXPECT_EQ(root.read("Root.json"), kCanonical);  // not even the valid file was written
}
