#include "humanoid_wbc/command_status_ledger.h"

namespace humanoid_wbc {

namespace {

bool ended(CommandState state) { return state != CommandState::Queued && state != CommandState::Executing; }

}  // namespace

CommandStatusLedger::CommandStatusLedger(double republish_period, double linger, double silence_limit)
    : republish_period_(republish_period), linger_(linger), silence_limit_(silence_limit) {}

void CommandStatusLedger::record(const CommandStatusUpdate& update, double now) {
  Entry& entry = entries_[update.command_id];
  // A final state is final: a late "executing" (a refusal racing a completion) does not reopen it.
  if (entry.ended_at >= 0.0) return;
  entry.latest = update;
  entry.updated_at = now;
  if (ended(update.state)) entry.ended_at = now;
}

const CommandStatusUpdate* CommandStatusLedger::latest(const std::string& command_id) const {
  auto found = entries_.find(command_id);
  return found == entries_.end() ? nullptr : &found->second.latest;
}

std::vector<CommandStatusUpdate> CommandStatusLedger::due(double now) {
  std::vector<CommandStatusUpdate> out;
  // A clock that went back (a simulator reset) starts the period over.
  if (now < last_republish_) last_republish_ = -1.0e9;
  if (now - last_republish_ < republish_period_ - 1e-9) return out;  // tolerance: sums of ticks
  last_republish_ = now;
  for (auto it = entries_.begin(); it != entries_.end();) {
    const Entry& entry = it->second;
    const double since_update = now - entry.updated_at;
    // Kept for silence_limit after the last word (an ended command's is its end): a command sent
    // again within it is known. One newer than now belongs to the clock before it went back.
    if (since_update > silence_limit_ || since_update < 0.0) {
      it = entries_.erase(it);
      continue;
    }
    const bool lingering = entry.ended_at < 0.0 || now - entry.ended_at <= linger_;
    // What was said within the period needs no repeat (an executing part reports each period).
    if (lingering && since_update >= republish_period_ - 1e-9) out.push_back(entry.latest);
    ++it;
  }
  return out;
}

}  // namespace humanoid_wbc
