#pragma once
// The root fields robot and operators both write, addressable by name for CRDT writes.

#include <optional>
#include <string>

#include "behavior_core/behavior_tree.h"

namespace behavior_core::sync {

enum class RootField : int {
  AutomaticExecution,
  NextExecutionIndex,
  ManualStepRequested,
  ConcurrencyEnabled,
  PreviewMode,
  ResetFailures,
};
constexpr int kRootFieldCount = 6;

const char* rootFieldName(RootField field);
std::optional<RootField> rootFieldByName(const std::string& name);
// The value as JSON text.
std::string rootFieldValue(const RootControls& controls, RootField field);
// Parses and sets; returns the reason on a type mismatch and changes nothing.
std::string setRootField(RootControls& controls, RootField field, const std::string& value_json);

// Status fields only the robot writes; an operator's write to one is refused.
bool isRobotOwnedField(const std::string& name);

}  // namespace behavior_core::sync
