// A node type from a package outside behavior_core loads by name through pluginlib and gets JSON
// I/O and execution from its field declaration alone.
#include <gtest/gtest.h>

#include <behavior_core/behavior_files.h>
#include <behavior_core/behavior_tree.h>
#include <behavior_core/offline_robot.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/tree_executor.h>

using namespace behavior_core;

TEST(OutOfCorePlugin, LoadsByNameRoundTripsAndExecutes) {
  PluginNodeTypeRegistry registry;
  ASSERT_NE(registry.find("behavior_plugin_example/CountTicks"), nullptr) << registry.knownTypesText();
  ASSERT_NE(registry.find("Sequence"), nullptr);

  const std::string text = R"({
  "type": "Sequence",
  "name": "Root",
  "children": [
    {
      "type": "behavior_plugin_example/CountTicks",
      "name": "Count",
      "executeAfter": "Previous",
      "ticks": 4
    }
  ]
}
)";
  BehaviorFiles files(std::filesystem::temp_directory_path(), registry);
  LoadResult loaded = files.parse(text, "inline");
  ASSERT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
  EXPECT_EQ(files.serialize(*loaded.root), text);

  OfflineRobot robot;  // the example type needs no robot
  BehaviorTree tree(loaded.root, makeExecutorFactory(registry, robot.context()));
  TreeExecutor executor(tree);
  tree.controls().automaticExecution = true;
  int ticks = 0;
  executor.tick(0.0);
  ASSERT_TRUE(tree.leaves()[0]->leaf.isExecuting);
  while (tree.controls().automaticExecution && ticks < 100) executor.tick(++ticks / 60.0);
  EXPECT_EQ(ticks, 4);
  EXPECT_FALSE(tree.leaves()[0]->leaf.hasFailed);
}

TEST(OutOfCorePlugin, ItsFieldChecksComeFromTheDeclaration) {
  PluginNodeTypeRegistry registry;
  BehaviorFiles files(std::filesystem::temp_directory_path(), registry);
  LoadResult loaded =
      files.parse(R"({"type": "behavior_plugin_example/CountTicks", "name": "C", "ticks": 0})", "inline");
  ASSERT_EQ(loaded.problems.size(), 1u);
  EXPECT_EQ(loaded.problems[0].format(), "inline: C: field 'ticks': 0 is below the minimum 1");
}
