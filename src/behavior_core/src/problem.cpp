#include "behavior_core/problem.h"

namespace behavior_core {

std::string Problem::format() const {
  if (line > 0) return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
  if (!node_path.empty()) return file + ": " + node_path + ": " + message;
  return file + ": " + message;
}

std::string formatProblems(const std::vector<Problem>& problems) {
  std::string text;
  for (const auto& problem : problems) text += problem.format() + "\n";
  return text;
}

}  // namespace behavior_core
