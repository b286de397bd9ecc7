#pragma once
// What the controller has said about each command, kept so that no single lost message decides an
// action: statuses go out on every change, and the newest per command again each republish period
// in which nothing was said of it, while it is queued or executing and for a linger time after it
// ended. A topic connection that is still being set up (a peer that just subscribed, a loaded host)
// drops the messages published before it is up, and an executor that misses a command's COMPLETED
// would wait out its timeout. The ledger also knows which ids it has taken, so a command the
// executor sends again (it heard nothing of it) runs once.

#include <map>
#include <string>
#include <vector>

#include "humanoid_wbc/part_command.h"

namespace humanoid_wbc {

class CommandStatusLedger {
 public:
  // republish_period, linger and silence_limit in s of the controller's clock.
  explicit CommandStatusLedger(double republish_period = 0.2, double linger = 2.0, double silence_limit = 60.0);

  // Every status published, at now (s).
  void record(const CommandStatusUpdate& update, double now);
  // The newest status of this id, if it has one (recorded and not yet forgotten: a command under
  // it was taken), else null. Valid until the next record() or due().
  const CommandStatusUpdate* latest(const std::string& command_id) const;
  // Once per republish period (else nothing): the newest status of each command that is queued or
  // executing, or ended at most linger ago, unless it was recorded within the period. Forgets a
  // command nothing was said of for silence_limit (an ended one: since its end), and all of them
  // when the clock went back (a simulator reset).
  std::vector<CommandStatusUpdate> due(double now);

 private:
  struct Entry {
    CommandStatusUpdate latest;
    double updated_at = 0.0;  // s, of the newest status
    double ended_at = -1.0;   // s; -1 while queued or executing
  };

  const double republish_period_, linger_, silence_limit_;
  double last_republish_ = -1.0e9;
  std::map<std::string, Entry> entries_;
};

}  // namespace humanoid_wbc
