// Benchmark of the behavior core: one full tick (every node updated, nothing triggered) for trees
// of 10 to 10,000 leaves, and JSON load time of the 1,000-leaf tree. Uses the real node type
// plugins. Prints "BENCH <name> key=value... value=<number>" lines.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "behavior_core/behavior_files.h"
#include "behavior_core/behavior_tree.h"
#include "behavior_core/offline_robot.h"
#include "behavior_core/plugin_node_type_registry.h"
#include "behavior_core/tree_executor.h"

using namespace behavior_core;
using Clock = std::chrono::steady_clock;

namespace {

// Sequences of ten Wait leaves under one root sequence, like behaviors made of reused subtrees.
NodeDefinition::Ptr buildTree(const NodeTypeRegistry& registry, int leaves) {
  NodeDefinition::Ptr root = registry.createDefinition("Sequence");
  root->name = "Root";
  NodeDefinition::Ptr group;
  for (int i = 0; i < leaves; ++i) {
    if (i % 10 == 0) {
      group = registry.createDefinition("Sequence");
      group->name = "Group " + std::to_string(i / 10);
      root->children().push_back(group);
    }
    NodeDefinition::Ptr leaf = registry.createDefinition("Wait");
    leaf->name = "Leaf " + std::to_string(i);
    group->children().push_back(leaf);
  }
  return root;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

int main() {
  PluginNodeTypeRegistry registry;
  if (registry.find("Sequence") == nullptr || registry.find("Wait") == nullptr) {
    std::fprintf(stderr, "node type plugins not found: %s\n", registry.knownTypesText().c_str());
    return 1;
  }
  OfflineRobot robot;  // the benchmark tree holds only control nodes and waits
  auto factory = makeExecutorFactory(registry, robot.context());

  for (int leaves : {10, 100, 1000, 10000}) {
    BehaviorTree tree(buildTree(registry, leaves), factory);
    TreeExecutor executor(tree);
    const std::size_t nodes = tree.nodes().size();
    // Enough ticks for about 0.2 s per sample; several samples, median reported.
    const int ticks = std::max(200, static_cast<int>(20'000'000 / nodes));
    double t = 0.0;
    executor.tick(t);  // derived info is computed once, outside the timing
    std::vector<double> samples;
    for (int sample = 0; sample < 7; ++sample) {
      auto start = Clock::now();
      for (int i = 0; i < ticks; ++i) executor.tick(t += 1.0 / 60.0);
      double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
      samples.push_back(ns / ticks / static_cast<double>(nodes));
    }
    std::printf("BENCH tick_ns_per_node nodes=%d total_nodes=%zu value=%.2f\n", leaves, nodes, median(samples));
  }

  auto dir = std::filesystem::temp_directory_path() / "behavior_core_bench";
  std::filesystem::create_directories(dir);
  BehaviorFiles files(dir, registry);
  NodeDefinition::Ptr tree = buildTree(registry, 1000);
  tree->setFilePath("Bench1000.json");
  if (!files.save(*tree).empty()) return 1;
  std::vector<double> load_ms;
  std::size_t loaded_nodes = 0;
  for (int i = 0; i < 15; ++i) {
    auto start = Clock::now();
    LoadResult loaded = files.loadRelative("Bench1000.json");
    load_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    if (!loaded.ok()) return 1;
    loaded_nodes = BehaviorTree(loaded.root).nodes().size();
  }
  std::printf("BENCH json_load_ms nodes=1000 total_nodes=%zu bytes=%ju value=%.3f\n", loaded_nodes,
              static_cast<std::uintmax_t>(std::filesystem::file_size(dir / "Bench1000.json")), median(load_ms));
  std::filesystem::remove_all(dir);
  return 0;
}
