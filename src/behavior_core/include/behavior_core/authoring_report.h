#pragma once
// What the edit log (edit_log.h) says about authoring: active time (the gaps between consecutive
// edits, leaving out gaps longer than max_gap, when nobody was at it), the edits by kind and by
// operator, and the time from the first edit to the first automatic run that succeeded after it.

#include <map>
#include <string>
#include <vector>

#include "behavior_core/edit_log.h"

namespace behavior_core {

struct AuthoringReport {
  int edits = 0;  // every entry but runs
  double active_seconds = 0.0;
  double first_edit_time = 0.0;
  double last_edit_time = 0.0;
  std::map<std::string, int> by_kind;
  std::map<std::string, int> by_operator;
  int runs_succeeded = 0;
  int runs_failed = 0;
  // From the first edit to the first successful automatic run after it; < 0 when there is none.
  double seconds_to_first_success = -1.0;
  std::string first_success_behavior;
};

// entries in log order; max_gap in s (2 min by the usual definition of active time).
AuthoringReport makeAuthoringReport(const std::vector<EditLogEntry>& entries, double max_gap = 120.0);
std::string formatAuthoringReport(const AuthoringReport& report);

}  // namespace behavior_core
