#pragma once
// Loading and saving behavior JSON files under one behaviors root.
//  - A child that is a file root is saved as {"file": "dir/Name.json"} relative to the root and
//    loaded recursively; a file referenced twice is one shared definition.
//  - Files are written in a stable key order with lengths rounded to 1 mm and angles to 0.01 deg,
//    atomically (temporary file + rename), and never outside the root.
//  - A load either returns a complete, valid definition tree or problems and nothing else.

#include <filesystem>
#include <string>
#include <vector>

#include "behavior_core/node_definition.h"
#include "behavior_core/node_type_registry.h"
#include "behavior_core/problem.h"

namespace behavior_core {

struct LoadResult {
  NodeDefinition::Ptr root;
  std::vector<Problem> problems;
  bool ok() const { return root != nullptr && problems.empty(); }
};

class BehaviorFiles {
 public:
  BehaviorFiles(std::filesystem::path behaviors_root, const NodeTypeRegistry& registry);

  const std::filesystem::path& root() const { return root_; }

  // path: absolute, or relative to the current directory. It must lie under the behaviors root.
  LoadResult load(const std::filesystem::path& path) const;
  // path relative to the behaviors root ("door/RightPullDoor.json"), as services and references use.
  LoadResult loadRelative(const std::string& relative_path) const;
  // One node (and its subtree) from JSON text; file references in it resolve against the root.
  // label names the input in problems.
  LoadResult parse(const std::string& json_text, const std::string& label) const;

  // Writes every file root in the tree, each once. Nothing is written when any target is invalid.
  // written, when given, receives the paths (relative to the root) of the files saved.
  std::vector<Problem> save(const NodeDefinition& root, std::vector<std::string>* written = nullptr) const;
  // Every .json file under the root, relative to it, sorted.
  std::vector<std::string> listBehaviors() const;
  // The exact text save() writes for one file root (or any node, inline).
  std::string serialize(const NodeDefinition& file_root) const;

  // The path relative to the root, or an error naming the problem when it lies outside it.
  bool relativeToRoot(const std::filesystem::path& path, std::string& relative, std::string& error) const;

 private:
  std::filesystem::path root_;
  const NodeTypeRegistry& registry_;
};

// Writes text to path through a temporary file and a rename, so readers never see half a file.
bool writeFileAtomically(const std::filesystem::path& path, const std::string& text, std::string& error);

}  // namespace behavior_core
