#include "behavior_core/authoring_report.h"

#include <cstdio>

namespace behavior_core {

AuthoringReport makeAuthoringReport(const std::vector<EditLogEntry>& entries, double max_gap) {
  AuthoringReport report;
  bool any_edit = false;
  double previous = 0.0;
  for (const EditLogEntry& entry : entries) {
    if (entry.kind == "run") {
      if (entry.outcome == "succeeded") {
        ++report.runs_succeeded;
        if (any_edit && report.seconds_to_first_success < 0.0) {
          report.seconds_to_first_success = entry.time - report.first_edit_time;
          report.first_success_behavior = entry.behavior;
        }
      } else {
        ++report.runs_failed;
      }
      continue;
    }
    ++report.edits;
    ++report.by_kind[entry.kind];
    ++report.by_operator[entry.operator_id.empty() ? "(unnamed)" : entry.operator_id];
    if (!any_edit) {
      report.first_edit_time = entry.time;
    } else {
      const double gap = entry.time - previous;
      if (gap > 0.0 && gap <= max_gap) report.active_seconds += gap;
    }
    any_edit = true;
    previous = entry.time;
    report.last_edit_time = entry.time;
  }
  return report;
}

std::string formatAuthoringReport(const AuthoringReport& report) {
  char line[160];
  std::string text;
  std::snprintf(line, sizeof(line), "edits: %d\nactive authoring time: %.0f s (%.1f min; gaps over 2 min left out)\n",
                report.edits, report.active_seconds, report.active_seconds / 60.0);
  text += line;
  text += "by kind:";
  for (const auto& [kind, count] : report.by_kind) text += " " + kind + "=" + std::to_string(count);
  text += "\nby operator:";
  for (const auto& [id, count] : report.by_operator) text += " " + id + "=" + std::to_string(count);
  std::snprintf(line, sizeof(line), "\nautomatic runs: %d succeeded, %d failed\n", report.runs_succeeded,
                report.runs_failed);
  text += line;
  if (report.seconds_to_first_success >= 0.0) {
    std::snprintf(line, sizeof(line), "first success after the first edit: %.0f s (%s)\n",
                  report.seconds_to_first_success, report.first_success_behavior.c_str());
    text += line;
  } else {
    text += "first success after the first edit: none yet\n";
  }
  return text;
}

}  // namespace behavior_core
