// The authoring report (authoring_report.h): active time leaves out pauses over 2 minutes, edits are
// counted by kind and operator, and the time to the first successful automatic run is measured
// from the first edit.
#include <gtest/gtest.h>

#include "behavior_core/authoring_report.h"

using behavior_core::EditLogEntry;
using behavior_core::makeAuthoringReport;

namespace {
EditLogEntry at(double time, const std::string& kind, const std::string& who = "alice",
                const std::string& outcome = "") {
  EditLogEntry entry;
  entry.time = time;
  entry.kind = kind;
  entry.operator_id = who;
  entry.outcome = outcome;
  entry.behavior = "door/LeftPullDoor.json";
  return entry;
}
}  // namespace

TEST(AuthoringReport, ActiveTimeLeavesOutPausesOverTwoMinutes) {
  auto report = makeAuthoringReport({at(0, "mirror"), at(30, "field"), at(90, "field"),  // 90 s active
                                     at(600, "field"),                                   // a 510 s pause
                                     at(650, "field", "bob")});                          // 50 s more
  EXPECT_EQ(report.edits, 5);
  EXPECT_DOUBLE_EQ(report.active_seconds, 140.0);
  EXPECT_EQ(report.by_kind.at("field"), 4);
  EXPECT_EQ(report.by_kind.at("mirror"), 1);
  EXPECT_EQ(report.by_operator.at("alice"), 4);
  EXPECT_EQ(report.by_operator.at("bob"), 1);
  EXPECT_DOUBLE_EQ(report.last_edit_time, 650.0);
}

TEST(AuthoringReport, TimeToTheFirstSuccessCountsFromTheFirstEdit) {
  auto report =
      makeAuthoringReport({at(5, "run", "", "succeeded"),  // before any edit: not the edited behavior's
                           at(100, "mirror"), at(130, "field"), at(200, "run", "", "failed"), at(220, "field"),
                           at(300, "run", "", "succeeded"), at(400, "run", "", "succeeded")});
  EXPECT_EQ(report.edits, 3);
  EXPECT_DOUBLE_EQ(report.seconds_to_first_success, 200.0);
  EXPECT_EQ(report.first_success_behavior, "door/LeftPullDoor.json");
  EXPECT_EQ(report.runs_succeeded, 3);
  EXPECT_EQ(report.runs_failed, 1);
  auto text = behavior_core::formatAuthoringReport(report);
  EXPECT_NE(text.find("edits: 3"), std::string::npos) << text;
  EXPECT_NE(text.find("first success after the first edit: 200 s"), std::string::npos) << text;
}

TEST(AuthoringReport, NoEditsNoSuccessSaysSo) {
  auto report = makeAuthoringReport({at(5, "run", "", "succeeded")});
  EXPECT_EQ(report.edits, 0);
  EXPECT_LT(report.seconds_to_first_success, 0.0);
  EXPECT_NE(behavior_core::formatAuthoringReport(report).find("none yet"), std::string::npos);
}
