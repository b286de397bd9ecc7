// Writes a behavior of about N nodes (sequences of nine Wait leaves) for the sync benchmark.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "behavior_core/behavior_files.h"
#include "behavior_core/plugin_node_type_registry.h"

using namespace behavior_core;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: make_bench_tree DIR NODES\n");
    return 2;
  }
  PluginNodeTypeRegistry registry;
  int nodes = std::atoi(argv[2]);
  auto root = registry.createDefinition("Sequence");
  root->name = "Bench";
  int made = 1;
  NodeDefinition::Ptr group;
  for (int i = 0; made < nodes; ++i) {
    if (i % 9 == 0) {
      group = registry.createDefinition("Sequence");
      group->name = "Group " + std::to_string(i / 9);
      root->children().push_back(group);
      ++made;
      continue;
    }
    NodeDefinition::Ptr leaf = registry.createDefinition("Wait");
    leaf->name = "Leaf " + std::to_string(i);
    group->children().push_back(leaf);
    ++made;
  }
  root->setFilePath("Bench.json");
  auto problems = BehaviorFiles(argv[1], registry).save(*root);
  if (!problems.empty()) std::fprintf(stderr, "%s", formatProblems(problems).c_str());
  return problems.empty() ? 0 : 1;
}
