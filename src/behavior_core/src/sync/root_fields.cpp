#include "behavior_core/sync/root_fields.h"

#include <nlohmann/json.hpp>

namespace behavior_core::sync {

namespace {
const char* kNames[kRootFieldCount] = {"automaticExecution", "nextExecutionIndex", "manualStepRequested",
                                       "concurrencyEnabled", "previewMode",        "resetFailures"};
}

const char* rootFieldName(RootField field) { return kNames[static_cast<int>(field)]; }

std::optional<RootField> rootFieldByName(const std::string& name) {
  for (int i = 0; i < kRootFieldCount; ++i)
    if (name == kNames[i]) return static_cast<RootField>(i);
  return std::nullopt;
}

std::string rootFieldValue(const RootControls& controls, RootField field) {
  switch (field) {
    case RootField::AutomaticExecution: return controls.automaticExecution ? "true" : "false";
    case RootField::NextExecutionIndex: return std::to_string(controls.nextExecutionIndex);
    case RootField::ManualStepRequested: return controls.manualStepRequested ? "true" : "false";
    case RootField::ConcurrencyEnabled: return controls.concurrencyEnabled ? "true" : "false";
    case RootField::PreviewMode: return controls.previewMode ? "true" : "false";
    case RootField::ResetFailures: return controls.resetFailuresRequested ? "true" : "false";
  }
  return "null";
}

std::string setRootField(RootControls& controls, RootField field, const std::string& value_json) {
  nlohmann::json value = nlohmann::json::parse(value_json, nullptr, false);
  if (value.is_discarded()) return "'" + value_json + "' is not JSON";
  if (field == RootField::NextExecutionIndex) {
    if (!value.is_number_integer()) return std::string(rootFieldName(field)) + " expects an integer";
    auto index = value.get<long long>();
    if (index < 0 || index > 1'000'000'000) return "next execution index " + value.dump() + " is out of range";
    controls.nextExecutionIndex = static_cast<int>(index);
    return {};
  }
  if (!value.is_boolean()) return std::string(rootFieldName(field)) + " expects true or false";
  bool flag = value.get<bool>();
  switch (field) {
    case RootField::AutomaticExecution: controls.automaticExecution = flag; break;
    case RootField::ManualStepRequested: controls.manualStepRequested = flag; break;
    case RootField::ConcurrencyEnabled: controls.concurrencyEnabled = flag; break;
    case RootField::PreviewMode: controls.previewMode = flag; break;
    case RootField::ResetFailures: controls.resetFailuresRequested = flag; break;
    case RootField::NextExecutionIndex: break;
  }
  return {};
}

bool isRobotOwnedField(const std::string& name) {
  for (const char* owned : {"id", "isActive", "leafIndex", "isNextForExecution", "canExecute", "cannotExecuteReason",
                            "isExecuting", "hasFailed", "log"})
    if (name == owned) return true;
  return false;
}

}  // namespace behavior_core::sync
