#include <gtest/gtest.h>

#include "humanoid_wbc/command_status_ledger.h"

namespace humanoid_wbc {
namespace {

CommandStatusUpdate status(const std::string& id, CommandState state) {
  CommandStatusUpdate update;
  update.command_id = id;
  update.state = state;
  return update;
}

std::vector<std::string> ids(const std::vector<CommandStatusUpdate>& updates) {
  std::vector<std::string> out;
  for (const auto& update : updates) out.push_back(update.command_id);
  return out;
}

std::vector<CommandState> states(const std::vector<CommandStatusUpdate>& updates) {
  std::vector<CommandState> out;
  for (const auto& update : updates) out.push_back(update.state);
  return out;
}

TEST(CommandStatusLedger, RepublishesAnExecutingCommandOncePerPeriod) {
  CommandStatusLedger ledger(0.2, 2.0, 60.0);
  ledger.record(status("hand#1", CommandState::Queued), 1.0);
  EXPECT_TRUE(ledger.due(1.0).empty()) << "just said";
  EXPECT_EQ(states(ledger.due(1.2)), std::vector<CommandState>{CommandState::Queued});
  EXPECT_TRUE(ledger.due(1.3).empty()) << "within the period";
  EXPECT_EQ(ids(ledger.due(1.4)), std::vector<std::string>{"hand#1"});
}

TEST(CommandStatusLedger, WhatWasSaidWithinThePeriodIsNotRepeated) {
  CommandStatusLedger ledger(0.2, 2.0, 60.0);
  ledger.record(status("arm#1", CommandState::Executing), 1.0);
  EXPECT_EQ(ids(ledger.due(1.2)), std::vector<std::string>{"arm#1"});
  ledger.record(status("arm#1", CommandState::Executing), 1.3);  // the part's own periodic report
  EXPECT_TRUE(ledger.due(1.4).empty());
  EXPECT_EQ(ids(ledger.due(1.6)), std::vector<std::string>{"arm#1"}) << "silent for a period again";
}

TEST(CommandStatusLedger, RepublishesTheNewestStatusOnly) {
  CommandStatusLedger ledger(0.2, 2.0, 60.0);
  ledger.record(status("walk#1", CommandState::Queued), 0.0);
  ledger.record(status("walk#1", CommandState::Executing), 0.1);
  ledger.record(status("walk#1", CommandState::Completed), 0.15);
  EXPECT_EQ(states(ledger.due(0.4)), std::vector<CommandState>{CommandState::Completed});
}

TEST(CommandStatusLedger, AnEndedCommandLingersThenIsOnlyKnownThenForgotten) {
  CommandStatusLedger ledger(0.2, 2.0, 60.0);
  ledger.record(status("arm#1", CommandState::Completed), 10.0);
  EXPECT_EQ(ids(ledger.due(10.2)), std::vector<std::string>{"arm#1"});
  EXPECT_EQ(ids(ledger.due(12.0)), std::vector<std::string>{"arm#1"}) << "at the end of the linger";
  EXPECT_TRUE(ledger.due(12.3).empty()) << "after the linger";
  EXPECT_NE(nullptr, ledger.latest("arm#1")) << "a resend of it is still recognized";
  ledger.due(70.5);
  EXPECT_EQ(nullptr, ledger.latest("arm#1")) << "forgotten after silence_limit";
}

TEST(CommandStatusLedger, AFinalStateIsNotReopened) {
  CommandStatusLedger ledger(0.2, 2.0, 60.0);
  ledger.record(status("neck#1", CommandState::Failed), 1.0);
  ledger.record(status("neck#1", CommandState::Executing), 1.1);
  EXPECT_EQ(states(ledger.due(1.2)), std::vector<CommandState>{CommandState::Failed});
}

TEST(CommandStatusLedger, UnknownIdsAreUnknown) {
  CommandStatusLedger ledger;
  EXPECT_EQ(nullptr, ledger.latest("leg#1"));
  ledger.record(status("leg#1", CommandState::Queued), 0.0);
  EXPECT_NE(nullptr, ledger.latest("leg#1"));
  EXPECT_EQ(nullptr, ledger.latest("leg#2"));
}

TEST(CommandStatusLedger, AClockThatWentBackForgetsEverything) {
  CommandStatusLedger ledger(0.2, 2.0, 60.0);
  ledger.record(status("walk#1", CommandState::Executing), 30.0);
  ledger.due(30.0);
  // The simulator was reset: its clock starts again near zero, and the old command is gone.
  EXPECT_TRUE(ledger.due(0.5).empty());
  EXPECT_EQ(nullptr, ledger.latest("walk#1"));
  ledger.record(status("walk#2", CommandState::Executing), 0.6);
  EXPECT_EQ(ids(ledger.due(0.8)), std::vector<std::string>{"walk#2"}) << "the period restarted with the clock";
}

TEST(CommandStatusLedger, ACommandNeverEndedIsForgottenAfterSilence) {
  CommandStatusLedger ledger(0.2, 2.0, 60.0);
  ledger.record(status("hand#1", CommandState::Executing), 0.0);
  EXPECT_EQ(ledger.due(59.0).size(), 1u);
  EXPECT_TRUE(ledger.due(61.0).empty());
  EXPECT_EQ(nullptr, ledger.latest("hand#1"));
}

}  // namespace
}  // namespace humanoid_wbc
