// The one loader of mirror tables: a good file, and bad ones refused with the file and the problem,
// the table left as it was.
#include <gtest/gtest.h>

#include <behavior_core/mirror_table_file.h>

#include "temp_behaviors_root.h"

using namespace behavior_core;

TEST(MirrorTableFile, LoadsTheJointGroups) {
  test_support::TempBehaviorsRoot dir;
  const auto path = dir.write("robot_mirror.yaml", "joint_groups:\n  arm: [1, -1, -1]\n  neck: [-1, 1]\n").string();
  MirrorTable table;
  std::string error;
  ASSERT_TRUE(loadMirrorTableFile(path, table, error)) << error;
  EXPECT_EQ(table.joint_signs.at("arm"), (std::vector<double>{1, -1, -1}));
  EXPECT_EQ(table.joint_signs.at("neck"), (std::vector<double>{-1, 1}));
}

TEST(MirrorTableFile, TheRobotsTableLoads) {
  MirrorTable table;
  std::string error;
  ASSERT_TRUE(loadMirrorTableFile(HUMANOID_MIRROR_TABLE, table, error)) << error;
  EXPECT_EQ(table.joint_signs.at("arm").size(), 7u);
}

TEST(MirrorTableFile, BadFilesAreRefusedWithTheFileAndTheProblem) {
  test_support::TempBehaviorsRoot dir;
  MirrorTable table;
  table.joint_signs["kept"] = {1};
  std::string error;
  const auto missing = (dir.path() / "none.yaml").string();
  EXPECT_FALSE(loadMirrorTableFile(missing, table, error));
  EXPECT_NE(error.find(missing), std::string::npos) << error;

  const auto no_groups = dir.write("a.yaml", "signs: [1]\n").string();
  EXPECT_FALSE(loadMirrorTableFile(no_groups, table, error));
  EXPECT_EQ(error, no_groups + ": expected a map 'joint_groups' of group names to lists of signs");

  const auto scalar = dir.write("b.yaml", "joint_groups:\n  arm: 1\n").string();
  EXPECT_FALSE(loadMirrorTableFile(scalar, table, error));
  EXPECT_EQ(error, scalar + ": joint_groups/arm must be a list of signs");

  const auto words = dir.write("c.yaml", "joint_groups:\n  arm: [1, minus]\n").string();
  EXPECT_FALSE(loadMirrorTableFile(words, table, error));
  EXPECT_NE(error.find(words), std::string::npos) << error;

  EXPECT_EQ(table.joint_signs.size(), 1u);  // unchanged through every refusal
  EXPECT_EQ(table.joint_signs.count("kept"), 1u);
}
