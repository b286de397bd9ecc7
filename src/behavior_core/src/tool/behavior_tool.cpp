// behavior_tool: validate, print, dry-run and mirror behavior files, for authors and CI.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "behavior_core/behavior_files.h"
#include "behavior_core/behavior_tree.h"
#include "behavior_core/dry_run.h"
#include "behavior_core/mirror.h"
#include "behavior_core/mirror_table_file.h"
#include "behavior_core/offline_robot.h"
#include "behavior_core/plugin_node_type_registry.h"
#include "behavior_core/tree_outline.h"

namespace fs = std::filesystem;
using namespace behavior_core;

namespace {

int usage() {
  std::cerr
      << "usage: behavior_tool [--root DIR] validate FILE...\n"
         "       behavior_tool [--root DIR] print FILE\n"
         "       behavior_tool [--root DIR] dry-run FILE [--fail NAME[:COUNT]]... [--no-concurrency] [--max-time SEC]\n"
         "       behavior_tool [--root DIR] mirror IN OUT [--mirror-table FILE]\n"
         "--root: the behaviors root file references resolve against (default: config/behaviors\n"
         "under the current directory when it exists, else the directory of the file given)\n";
  return 2;
}

fs::path defaultRoot(const std::string& file) {
  if (fs::is_directory("config/behaviors")) return "config/behaviors";
  fs::path parent = fs::path(file).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

bool parseFailure(const std::string& spec, FailurePlan& plan) {
  auto colon = spec.rfind(':');
  if (colon == std::string::npos) {
    plan.add(spec, 1);
    return true;
  }
  try {
    std::size_t used = 0;
    int count = std::stoi(spec.substr(colon + 1), &used);
    if (used != spec.size() - colon - 1 || count < 0) return false;
    plan.add(spec.substr(0, colon), count);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

int mirrorFile(const BehaviorFiles& files, const std::string& in, const std::string& out,
               const std::string& table_path) {
  MirrorTable table;
  std::string error;
  if (!loadMirrorTableFile(table_path, table, error)) {
    std::cerr << error << "\n";
    return 1;
  }
  std::string out_relative;
  if (!files.relativeToRoot(out, out_relative, error)) {
    std::cerr << out << ": " << error << "\n";
    return 1;
  }
  LoadResult result = files.load(in);
  if (!result.ok()) {
    std::cerr << formatProblems(result.problems);
    return 1;
  }
  std::vector<std::string> kept;
  error = mirrorSubtree(*result.root, table, &kept);
  if (!error.empty()) {
    std::cerr << in << ": " << error << "\n";
    return 1;
  }
  for (const auto& file : kept)
    std::cerr << "note: " << file << " is another file and was kept; mirror it on its own\n";
  if (!writeFileAtomically(files.root() / out_relative, files.serialize(*result.root), error)) {
    std::cerr << out << ": " << error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string root_arg;
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--root") {
      if (i + 1 >= args.size()) return usage();
      root_arg = args[++i];
    } else {
      rest.push_back(args[i]);
    }
  }
  if (rest.size() < 2) return usage();
  const std::string command = rest[0];

  // The registry outlives every definition: their code lives in the plugin libraries.
  PluginNodeTypeRegistry registry;
  for (const auto& error : registry.loadErrors()) std::cerr << "warning: " << error << "\n";
  auto filesFor = [&](const std::string& file) {
    return BehaviorFiles(root_arg.empty() ? defaultRoot(file) : fs::path(root_arg), registry);
  };

  if (command == "validate") {
    bool all_valid = true;
    for (std::size_t i = 1; i < rest.size(); ++i) {
      LoadResult result = filesFor(rest[i]).load(rest[i]);
      for (const auto& problem : result.problems) std::cout << problem.format() << "\n";
      all_valid = all_valid && result.ok();
    }
    return all_valid ? 0 : 1;
  }

  const std::string file = rest[1];
  if (command == "print") {
    if (rest.size() != 2) return usage();
    LoadResult result = filesFor(file).load(file);
    if (!result.ok()) {
      std::cerr << formatProblems(result.problems);
      return 1;
    }
    BehaviorTree tree(result.root);
    std::cout << formatOutline(tree);
    return 0;
  }

  if (command == "mirror") {
    std::string table = BEHAVIOR_DEFAULT_MIRROR_TABLE;
    if (rest.size() == 5 && rest[3] == "--mirror-table")
      table = rest[4];
    else if (rest.size() != 3)
      return usage();
    return mirrorFile(filesFor(file), file, rest[2], table);
  }

  if (command == "dry-run") {
    FailurePlan plan;
    DryRunOptions options;
    for (std::size_t i = 2; i < rest.size(); ++i) {
      if (rest[i] == "--fail" && i + 1 < rest.size()) {
        if (!parseFailure(rest[++i], plan)) {
          std::cerr << "--fail expects NAME or NAME:COUNT with COUNT >= 0, got '" << rest[i] << "'\n";
          return 2;
        }
      } else if (rest[i] == "--no-concurrency") {
        options.concurrency = false;
      } else if (rest[i] == "--max-time" && i + 1 < rest.size()) {
        char* end = nullptr;
        options.max_time_s = std::strtod(rest[++i].c_str(), &end);
        if (end == nullptr || *end != '\0' || !(options.max_time_s > 0)) {
          std::cerr << "--max-time expects a positive number of seconds\n";
          return 2;
        }
      } else {
        return usage();
      }
    }
    LoadResult result = filesFor(file).load(file);
    if (!result.ok()) {
      std::cerr << formatProblems(result.problems);
      return 1;
    }
    OfflineRobot robot;  // a dry run commands no robot
    BehaviorTree tree(result.root, makeDryRunExecutorFactory(registry, plan, robot.context()));
    DryRunOutcome outcome = runDryRun(tree, options, std::cout);
    return outcome == DryRunOutcome::Done ? 0 : outcome == DryRunOutcome::Halted ? 1 : 3;
  }
  return usage();
}
