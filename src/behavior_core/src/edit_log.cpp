#include "behavior_core/edit_log.h"

#include <filesystem>

#include <nlohmann/json.hpp>

namespace behavior_core {

std::string toJsonLine(const EditLogEntry& entry) {
  nlohmann::ordered_json line;
  line["time"] = entry.time;
  line["operator"] = entry.operator_id;
  line["kind"] = entry.kind;
  if (entry.node_id != 0) line["nodeId"] = entry.node_id;
  if (!entry.node.empty()) line["node"] = entry.node;
  if (!entry.field.empty()) line["field"] = entry.field;
  if (!entry.before.empty()) line["before"] = entry.before;
  if (!entry.after.empty()) line["after"] = entry.after;
  if (!entry.behavior.empty()) line["behavior"] = entry.behavior;
  if (!entry.outcome.empty()) line["outcome"] = entry.outcome;
  if (!entry.undoes.empty()) line["undoes"] = entry.undoes;
  return line.dump();
}

std::string parseJsonLine(const std::string& line, EditLogEntry& entry) {
  nlohmann::json parsed = nlohmann::json::parse(line, nullptr, false);
  if (parsed.is_discarded()) return "not JSON";
  if (!parsed.is_object()) return "not a JSON object";
  if (!parsed.contains("time") || !parsed["time"].is_number()) return "no number 'time'";
  if (!parsed.contains("kind") || !parsed["kind"].is_string()) return "no string 'kind'";
  auto text = [&](const char* key) -> std::string {
    auto found = parsed.find(key);
    return found != parsed.end() && found->is_string() ? found->get<std::string>() : "";
  };
  entry = EditLogEntry{};
  entry.time = parsed["time"].get<double>();
  entry.kind = parsed["kind"].get<std::string>();
  entry.operator_id = text("operator");
  auto id = parsed.find("nodeId");
  if (id != parsed.end() && id->is_number_unsigned()) entry.node_id = id->get<std::uint32_t>();
  entry.node = text("node");
  entry.field = text("field");
  entry.before = text("before");
  entry.after = text("after");
  entry.behavior = text("behavior");
  entry.outcome = text("outcome");
  entry.undoes = text("undoes");
  return {};
}

EditLogFile::EditLogFile(const std::string& path) : path_(path) {
  if (path_.empty()) return;
  std::error_code ignored;
  const auto parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
  out_.open(path_, std::ios::app);
}

void EditLogFile::append(const EditLogEntry& entry) {
  if (path_.empty() || !out_.good()) return;
  out_ << toJsonLine(entry) << '\n';
  out_.flush();
}

std::vector<EditLogEntry> readEditLog(const std::string& path, double since, std::vector<std::string>& problems) {
  std::vector<EditLogEntry> entries;
  std::ifstream in(path);
  if (!in) {
    problems.push_back(path + ": cannot read the edit log");
    return entries;
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    EditLogEntry entry;
    std::string why = parseJsonLine(line, entry);
    if (!why.empty()) {
      problems.push_back(path + ":" + std::to_string(number) + ": " + why);
      continue;
    }
    if (entry.time >= since) entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace behavior_core
