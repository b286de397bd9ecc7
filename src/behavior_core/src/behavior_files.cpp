#include "behavior_core/behavior_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "behavior_core/definition_fields.h"
#include "behavior_core/tree_validation.h"

namespace behavior_core {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

bool readFile(const fs::path& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return static_cast<bool>(in) || in.eof();
}

// Line and column (1-based) of a byte offset; nlohmann reports the offset one past the bad byte.
void lineAndColumn(const std::string& text, std::size_t byte, int& line, int& column) {
  line = 1;
  column = 1;
  std::size_t end = byte == 0 ? 0 : std::min(byte - 1, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

// "syntax error while parsing value - unexpected '}'" from nlohmann's longer message.
std::string syntaxMessage(const std::string& what) {
  auto column = what.find("column ");
  auto colon = column == std::string::npos ? what.find("]") : what.find(": ", column);
  if (colon == std::string::npos) return what;
  return what.substr(colon + (what[colon] == ']' ? 2 : 2));
}

class LoadSession {
 public:
  LoadSession(const BehaviorFiles& files, const NodeTypeRegistry& registry, std::string root_label)
      : files_(files), registry_(registry), root_label_(std::move(root_label)) {}

  std::vector<Problem> problems;

  NodeDefinition::Ptr loadFile(const std::string& relative, const std::string& label) {
    if (auto cached = loaded_.find(relative); cached != loaded_.end()) return cached->second;
    std::string text;
    if (!readFile(files_.root() / relative, text)) {
      problems.push_back({label, 0, 0, "", "cannot read the file (missing or unreadable)"});
      return nullptr;
    }
    return parseText(text, label, relative);
  }

  // relative is empty for text that is not a file (an added node).
  NodeDefinition::Ptr parseText(const std::string& text, const std::string& label, const std::string& relative) {
    ordered_json json;
    try {
      json = ordered_json::parse(text);
    } catch (const ordered_json::parse_error& error) {
      Problem problem{label, 0, 0, "", syntaxMessage(error.what())};
      lineAndColumn(text, error.byte, problem.line, problem.column);
      if (problem.line == 0) problem.line = 1;
      problems.push_back(problem);
      return nullptr;
    } catch (const ordered_json::exception& error) {  // e.g. a number too large for a double
      problems.push_back({label, 0, 0, "", syntaxMessage(error.what())});
      return nullptr;
    }
    if (!relative.empty()) stack_.push_back(relative);
    NodeDefinition::Ptr definition = parseNode(json, label, "", 0);
    if (!relative.empty()) {
      stack_.pop_back();
      if (definition) {
        definition->setFilePath(relative);
        loaded_[relative] = definition;
      }
    }
    return definition;
  }

 private:
  void problem(const std::string& file, const std::string& path, std::string message) {
    problems.push_back({file, 0, 0, path, std::move(message)});
  }

  NodeDefinition::Ptr parseReference(const ordered_json& json, const std::string& file, const std::string& path) {
    if (json.size() != 1) {
      problem(file, path, "a file reference holds only \"file\"");
      return nullptr;
    }
    if (!json["file"].is_string()) {
      problem(file, path, "\"file\" must be a path relative to the behaviors root");
      return nullptr;
    }
    const std::string& reference = json["file"].get_ref<const std::string&>();
    std::string relative, error;
    if (reference.empty() || fs::path(reference).is_absolute()) {
      problem(file, path, "file reference '" + reference + "' must be a path relative to the behaviors root");
      return nullptr;
    }
    if (!files_.relativeToRoot(files_.root() / reference, relative, error)) {
      problem(file, path, error);
      return nullptr;
    }
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      if (stack_[i] != relative) continue;
      std::string cycle;
      for (std::size_t j = i; j < stack_.size(); ++j) cycle += stack_[j] + " -> ";
      problem(file, path, "file reference cycle: " + cycle + relative);
      return nullptr;
    }
    std::string label = (fs::path(root_label_) / relative).string();
    if (!loaded_.count(relative) && !fs::exists(files_.root() / relative)) {
      problem(file, path, "missing file '" + relative + "' (looked for " + label + ")");
      return nullptr;
    }
    return loadFile(relative, label);
  }

  NodeDefinition::Ptr parseNode(const ordered_json& json, const std::string& file, const std::string& parent_path,
                                std::size_t index) {
    std::string here = parent_path.empty() ? "" : parent_path + "/";
    if (!json.is_object()) {
      problem(file, here + "#" + std::to_string(index),
              std::string("a node must be a JSON object, got ") + json.type_name());
      return nullptr;
    }
    if (json.contains("name") && json["name"].is_string() && !json["name"].get_ref<const std::string&>().empty())
      here += json["name"].get_ref<const std::string&>();
    else
      here += "#" + std::to_string(index);
    if (json.contains("file")) return parseReference(json, file, here);

    if (!json.contains("type")) {
      problem(file, here, "missing field 'type'");
      return nullptr;
    }
    if (!json["type"].is_string()) {
      problem(file, here, "field 'type': expected text");
      return nullptr;
    }
    const std::string& type_name = json["type"].get_ref<const std::string&>();
    NodeDefinition::Ptr definition = registry_.createDefinition(type_name);
    if (!definition) {
      problem(file, here, "unknown node type '" + type_name + "' (known types: " + registry_.knownTypesText() + ")");
      return nullptr;
    }

    bool ok = true;
    for (auto& message : readFields(*definition, json, true, {"type", "children"})) {
      problem(file, here, std::move(message));
      ok = false;
    }

    if (json.contains("children")) {
      const auto& children = json["children"];
      if (definition->isLeaf()) {
        problem(file, here, "a " + type_name + " node is a leaf and cannot have children");
        return nullptr;
      }
      if (!children.is_array()) {
        problem(file, here, std::string("field 'children': expected a list, got ") + children.type_name());
        return nullptr;
      }
      for (std::size_t i = 0; i < children.size(); ++i) {
        NodeDefinition::Ptr child = parseNode(children[i], file, here, i);
        if (child)
          definition->children().push_back(std::move(child));
        else
          ok = false;
      }
    }
    return ok ? definition : nullptr;
  }

  const BehaviorFiles& files_;
  const NodeTypeRegistry& registry_;
  std::string root_label_;
  std::map<std::string, NodeDefinition::Ptr> loaded_;
  std::vector<std::string> stack_;
};

ordered_json toJson(const NodeDefinition& node, bool is_file_top) {
  if (!is_file_top && !node.filePath().empty()) return ordered_json{{"file", node.filePath()}};
  ordered_json json = ordered_json::object();
  json["type"] = node.typeName();
  writeFields(node, json);
  if (!node.isLeaf()) {
    ordered_json children = ordered_json::array();
    for (const auto& child : node.children()) children.push_back(toJson(*child, false));
    json["children"] = std::move(children);
  }
  return json;
}

void collectFileRoots(const NodeDefinition& node, std::vector<const NodeDefinition*>& roots,
                      std::set<const NodeDefinition*>& seen) {
  if (!node.filePath().empty()) {
    if (!seen.insert(&node).second) return;
    roots.push_back(&node);
  }
  for (const auto& child : node.children()) collectFileRoots(*child, roots, seen);
}

}  // namespace

BehaviorFiles::BehaviorFiles(fs::path behaviors_root, const NodeTypeRegistry& registry)
    : root_(std::move(behaviors_root).lexically_normal()), registry_(registry) {}

bool BehaviorFiles::relativeToRoot(const fs::path& path, std::string& relative, std::string& error) const {
  std::error_code ec;
  fs::path root = fs::weakly_canonical(fs::absolute(root_, ec), ec);
  fs::path target = fs::weakly_canonical(fs::absolute(path, ec), ec);
  fs::path rel = target.lexically_relative(root);
  if (ec || rel.empty() || rel == "." || *rel.begin() == "..") {
    error = "path '" + path.string() + "' is outside the behaviors root '" + root_.string() + "'";
    return false;
  }
  relative = rel.generic_string();
  return true;
}

LoadResult BehaviorFiles::load(const fs::path& path) const {
  LoadResult result;
  std::string relative, error;
  if (!relativeToRoot(path, relative, error)) {
    result.problems.push_back({path.string(), 0, 0, "", error});
    return result;
  }
  LoadSession session(*this, registry_, root_.string());
  NodeDefinition::Ptr root = session.loadFile(relative, path.string());
  result.problems = std::move(session.problems);
  if (root && result.problems.empty()) result.problems = validateReferences(*root, path.string(), root_.string());
  if (result.problems.empty()) result.root = std::move(root);
  return result;
}

LoadResult BehaviorFiles::loadRelative(const std::string& relative_path) const {
  if (relative_path.empty() || fs::path(relative_path).is_absolute()) {
    LoadResult result;
    result.problems.push_back(
        {relative_path, 0, 0, "", "expected a path relative to the behaviors root '" + root_.string() + "'"});
    return result;
  }
  return load(root_ / relative_path);
}

LoadResult BehaviorFiles::parse(const std::string& json_text, const std::string& label) const {
  LoadResult result;
  LoadSession session(*this, registry_, root_.string());
  NodeDefinition::Ptr root = session.parseText(json_text, label, "");
  result.problems = std::move(session.problems);
  if (root && result.problems.empty()) result.problems = validateReferences(*root, label, root_.string());
  if (result.problems.empty()) result.root = std::move(root);
  return result;
}

std::string BehaviorFiles::serialize(const NodeDefinition& file_root) const {
  return toJson(file_root, true).dump(2) + "\n";
}

std::vector<std::string> BehaviorFiles::listBehaviors() const {
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root_, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it->is_regular_file() && it->path().extension() == ".json")
      files.push_back(it->path().lexically_relative(root_).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Problem> BehaviorFiles::save(const NodeDefinition& root, std::vector<std::string>* written) const {
  std::vector<Problem> problems;
  if (root.filePath().empty()) {
    problems.push_back({root.name, 0, 0, "", "the root node has no file path to save to"});
    return problems;
  }
  std::vector<const NodeDefinition*> file_roots;
  std::set<const NodeDefinition*> seen;
  collectFileRoots(root, file_roots, seen);

  // Everything is checked and serialized before the first byte is written.
  std::vector<std::pair<fs::path, std::string>> writes;
  for (const NodeDefinition* file_root : file_roots) {
    std::string relative, error;
    fs::path target = root_ / file_root->filePath();
    if (fs::path(file_root->filePath()).is_absolute() || !relativeToRoot(target, relative, error)) {
      problems.push_back({file_root->filePath(), 0, 0, "", error.empty() ? "absolute paths are not allowed" : error});
      continue;
    }
    writes.emplace_back(target, serialize(*file_root));
  }
  if (!problems.empty()) return problems;
  for (const auto& [target, text] : writes) {
    std::string existing, error;
    if (readFile(target, existing) && existing == text) continue;  // unchanged files keep their mtime
    if (!writeFileAtomically(target, text, error)) {
      problems.push_back({target.string(), 0, 0, "", error});
    } else if (written != nullptr) {
      written->push_back(target.lexically_relative(root_).generic_string());
    }
  }
  return problems;
}

bool writeFileAtomically(const fs::path& path, const std::string& text, std::string& error) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  fs::path temporary = path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    error = "cannot create " + temporary.string();
    return false;
  }
  std::size_t written = 0;
  while (written < text.size()) {
    ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  bool ok = written == text.size() && ::fsync(fd) == 0;
  ok = ::close(fd) == 0 && ok;
  if (ok) ok = ::rename(temporary.c_str(), path.c_str()) == 0;
  if (!ok) {
    fs::remove(temporary, ec);
    error = "cannot write " + path.string();
  }
  return ok;
}

}  // namespace behavior_core
