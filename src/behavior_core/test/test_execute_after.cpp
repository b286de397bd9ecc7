// The one executeAfter rule (execute_after.h), and the tree executor and the validation of files
// and edits agreeing with it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <behavior_core/behavior_files.h>
#include <behavior_core/execute_after.h>
#include <behavior_core/offline_robot.h>
#include <behavior_core/tree_executor.h>
#include <behavior_core/tree_validation.h>

#include "temp_behaviors_root.h"
#include "test_node_types.h"

using namespace behavior_core;

namespace {

ExecuteAfterTarget resolve(const std::vector<std::string>& names, int index, const std::string& after) {
  return resolveExecuteAfter(after, index, [&names](int j) -> const std::string& { return names[j]; });
}

}  // namespace

TEST(ExecuteAfter, BeginningPreviousAndEmpty) {
  const std::vector<std::string> names{"A", "B", "C"};
  EXPECT_EQ(resolve(names, 2, kExecuteAfterBeginning).index, -1);
  EXPECT_EQ(resolve(names, 2, kExecuteAfterPrevious).index, 1);
  EXPECT_EQ(resolve(names, 2, "").index, 1);
  EXPECT_EQ(resolve(names, 0, kExecuteAfterPrevious).index, -1);
  EXPECT_FALSE(resolve(names, 2, kExecuteAfterPrevious).named);
  EXPECT_TRUE(resolve(names, 2, kExecuteAfterPrevious).problem.empty());
}

TEST(ExecuteAfter, ANameIsTheNearestEarlierLeafWithThatName) {
  const std::vector<std::string> names{"Grasp", "Pull", "Grasp", "Release"};
  const auto target = resolve(names, 3, "Grasp");
  EXPECT_EQ(target.index, 2);
  EXPECT_TRUE(target.named);
  EXPECT_TRUE(target.problem.empty());
  EXPECT_EQ(resolve(names, 1, "Grasp").index, 0);
}

TEST(ExecuteAfter, ALaterOrUnknownNameIsAProblemAndFallsBackToThePreviousLeaf) {
  const std::vector<std::string> names{"A", "B", "C"};
  auto later = resolve(names, 1, "C");
  EXPECT_EQ(later.index, 0);
  EXPECT_EQ(later.problem, "executeAfter 'C' names no earlier leaf");
  EXPECT_EQ(resolve(names, 1, "B").problem, "executeAfter 'B' names no earlier leaf");  // itself
  EXPECT_EQ(resolve(names, 2, "Nope").problem, "executeAfter 'Nope' names no earlier leaf");
}

TEST(ExecuteAfter, TheExecutorAndTheValidationApplyTheSameRule) {
  StaticNodeTypeRegistry registry;
  test_support::registerTestTypes(registry);
  test_support::TempBehaviorsRoot root;
  BehaviorFiles files(root.path(), registry);
  const char* text = R"({"type": "Sequence", "name": "Root", "children": [
    {"type": "Reach", "name": "A", "x": 0, "yawDeg": 0, "trajectoryDuration": 1, "side": "left"},
    {"type": "Reach", "name": "B", "x": 0, "yawDeg": 0, "trajectoryDuration": 1, "side": "left"},
    {"type": "Reach", "name": "C", "executeAfter": "A", "x": 0, "yawDeg": 0, "trajectoryDuration": 1, "side": "left"}]})";
  LoadResult loaded = files.parse(text, "inline");
  ASSERT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
  OfflineRobot robot;
  BehaviorTree tree(loaded.root, makeExecutorFactory(registry, robot.context()));
  TreeExecutor executor(tree);
  executor.tick(0.0);
  EXPECT_EQ(executor.executeAfterIndex(2), 0);
  EXPECT_EQ(executor.executeAfterIndex(1), 0);

  // B now names C, which comes after it: both refuse it with the same words.
  tree.leaves()[1]->definition().executeAfter = "C";
  tree.markDefinitionsChanged();
  executor.tick(1.0 / 60);
  EXPECT_FALSE(tree.leaves()[1]->leaf.canExecute);
  EXPECT_EQ(tree.leaves()[1]->leaf.cannotExecuteReason, "executeAfter 'C' names no earlier leaf");
  auto problems = validateReferences(*tree.rootDefinition(), "inline", root.path().string());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].message, "executeAfter 'C' names no earlier leaf");
}
