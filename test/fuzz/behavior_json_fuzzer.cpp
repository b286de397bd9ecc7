// libFuzzer target for the behavior JSON loader: any input must load or be refused with problems,
// never crash; whatever loads must serialize to a fixed point, mirror twice back to the same text
// when it mirrors at all, and survive a short dry run.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <behavior_core/behavior_files.h>
#include <behavior_core/dry_run.h>
#include <behavior_core/mirror.h>
#include <behavior_core/mirror_table_file.h>
#include <behavior_core/node_type_registry.h>
#include <behavior_core/offline_robot.h>
#include <behavior_core/tree_executor.h>

#include "fuzz_types_registry.h"

using namespace behavior_core;

namespace {

// A behaviors root with a file to reference and one that references itself.
const std::filesystem::path& root() {
  static std::filesystem::path path = [] {
    auto dir = std::filesystem::temp_directory_path() / ("behavior_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "sub");
    std::ofstream(dir / "sub/Part.json")
        << R"({"type": "Sequence", "name": "Part", "children": [{"type": "Wait", "name": "W", "duration": 0.1}]})";
    std::ofstream(dir / "Loop.json") << R"({"type": "Sequence", "name": "Loop", "children": [{"file": "Loop.json"}]})";
    return dir;
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  BehaviorFiles files(root(), fuzzTypesRegistry());
  LoadResult loaded = files.parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  if (!loaded.ok()) {
    if (loaded.problems.empty()) std::abort();  // a refusal must say why
    return 0;
  }
  std::string once = files.serialize(*loaded.root);
  LoadResult again = files.parse(once, "fuzz-again");
  if (!again.ok() || files.serialize(*again.root) != once) std::abort();

  // The humanoid's joint groups, through the one loader of mirror tables.
  static const MirrorTable table = [] {
    MirrorTable loaded;
    std::string error;
    if (!loadMirrorTableFile(FUZZ_MIRROR_TABLE, loaded, error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      std::abort();
    }
    return loaded;
  }();
  if (mirrorSubtree(*again.root, table).empty()) {
    if (!mirrorSubtree(*again.root, table).empty() || files.serialize(*again.root) != once) std::abort();
  }

  FailurePlan plan;
  static OfflineRobot robot;
  BehaviorTree tree(loaded.root, makeDryRunExecutorFactory(fuzzTypesRegistry(), plan, robot.context()));
  TreeExecutor executor(tree);
  tree.controls().automaticExecution = true;
  for (int tick = 0; tick < 20; ++tick) executor.tick(tick / 60.0);
  return 0;
}
