#include "behavior_core/mirror.h"

#include <cctype>
#include <functional>
#include <utility>

#include <nlohmann/json.hpp>

namespace behavior_core {

using nlohmann::ordered_json;

namespace {

bool isLower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool isUpper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool isLetter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }

// Whether word (one of the six spellings) stands on its own at text[at].
bool standsAlone(const std::string& text, std::size_t at, const std::string& word) {
  if (text.compare(at, word.size(), word) != 0) return false;
  const char before = at > 0 ? text[at - 1] : ' ';
  const std::size_t end = at + word.size();
  const char after = end < text.size() ? text[end] : ' ';
  if (isUpper(word[1])) return !isUpper(before) && !isUpper(after);  // LEFT
  if (isUpper(word[0])) return !isLower(after);                      // Left: camel-case part
  return !isLetter(before) && !isLower(after);                       // left
}

MirrorRule effectiveRule(const FieldSpec& spec) {
  if (spec.mirror != MirrorRule::Default) return spec.mirror;
  if (spec.kind == FieldKind::NodeReference || spec.kind == FieldKind::FrameName || spec.name == "name")
    return MirrorRule::SwapSides;
  return MirrorRule::Keep;
}

std::string negateNumbers(ordered_json& value, const std::vector<std::size_t>& indices) {
  if (value.is_number()) {
    value = -value.get<double>();
    return {};
  }
  if (!value.is_array()) return "expected a number or a list of numbers to negate";
  for (std::size_t i = 0; i < value.size(); ++i) {
    bool chosen = indices.empty();
    for (std::size_t index : indices) chosen = chosen || index == i;
    if (!chosen) continue;
    if (!value[i].is_number()) return "element " + std::to_string(i) + " is not a number";
    value[i] = -value[i].get<double>();
  }
  return {};
}

}  // namespace

std::string swapSides(const std::string& text) {
  static const std::pair<std::string, std::string> kSwaps[] = {{"left", "right"}, {"right", "left"}, {"Left", "Right"},
                                                               {"Right", "Left"}, {"LEFT", "RIGHT"}, {"RIGHT", "LEFT"}};
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    bool swapped = false;
    for (const auto& [from, to] : kSwaps) {
      if (!standsAlone(text, at, from)) continue;
      out += to;
      at += from.size();
      swapped = true;
      break;
    }
    if (!swapped) out += text[at++];
  }
  return out;
}

std::string mirrorValue(const FieldSpec& spec, const MirrorTable& table, ordered_json& value) {
  ordered_json result = value;
  std::string error;
  switch (effectiveRule(spec)) {
    case MirrorRule::Default:
    case MirrorRule::Keep: break;
    case MirrorRule::SwapSides:
      if (result.is_string()) result = swapSides(result.get<std::string>());
      break;
    case MirrorRule::Negate: error = negateNumbers(result, {}); break;
    case MirrorRule::Pose:
      if (result.is_array() && result.empty()) break;  // no pose set
      if (!result.is_array() || result.size() != 6) return "expected a pose [x, y, z, rollDeg, pitchDeg, yawDeg]";
      error = negateNumbers(result, {1, 3, 5});
      break;
    case MirrorRule::JointTable: {
      auto group = table.joint_signs.find(spec.mirror_group);
      if (group == table.joint_signs.end())
        return "the robot's mirror table has no joint group '" + spec.mirror_group + "'";
      if (!result.is_array()) return "expected a list of joint angles";
      if (result.empty()) break;  // no jointspace goal set
      if (result.size() != group->second.size())
        return "has " + std::to_string(result.size()) + " joint angles; mirror group '" + spec.mirror_group + "' has " +
               std::to_string(group->second.size());
      for (std::size_t i = 0; i < result.size(); ++i) {
        if (!result[i].is_number()) return "element " + std::to_string(i) + " is not a number";
        result[i] = result[i].get<double>() * group->second[i];
      }
      break;
    }
  }
  if (!error.empty()) return error;
  if (spec.kind == FieldKind::RecordList && result.is_array()) {
    for (std::size_t i = 0; i < result.size(); ++i) {
      if (!result[i].is_object()) continue;
      for (const FieldSpec& column : spec.columns) {
        auto found = result[i].find(column.name);
        if (found == result[i].end()) continue;
        error = mirrorValue(column, table, *found);
        if (!error.empty()) return "element " + std::to_string(i) + " '" + column.name + "': " + error;
      }
    }
  }
  value = std::move(result);
  return {};
}

std::string mirrorSubtree(NodeDefinition& root, const MirrorTable& table, std::vector<std::string>* kept_files) {
  struct Undo {
    Field* field;
    ordered_json before;
  };
  std::vector<Undo> applied;
  std::string error;
  std::function<bool(NodeDefinition&)> visit = [&](NodeDefinition& node) {
    const std::string label = node.name;  // errors name the node as the author knows it
    for (const auto& field : node.fields().all()) {
      ordered_json before;
      field->write(before);
      ordered_json after = before;
      std::string problem = mirrorValue(field->spec(), table, after);
      if (problem.empty() && after != before) problem = field->read(after);
      if (!problem.empty()) {
        error = "node '" + label + "' field '" + field->name() + "': " + problem;
        return false;
      }
      if (after != before) applied.push_back({field.get(), std::move(before)});
    }
    for (const auto& child : node.children()) {
      if (!child->filePath().empty()) {
        if (kept_files) kept_files->push_back(child->filePath());
        continue;
      }
      if (!visit(*child)) return false;
    }
    return true;
  };
  if (!visit(root)) {
    for (auto it = applied.rbegin(); it != applied.rend(); ++it) it->field->read(it->before);
    if (kept_files) kept_files->clear();
    return error;
  }
  return {};
}

}  // namespace behavior_core
