#pragma once
// What one body part holds: the command it runs and the ones queued after it. Pure bookkeeping
// of which command runs and what is reported about the others (queued, replaced, stopped).

#include <deque>
#include <string>
#include <vector>

#include "humanoid_wbc/part_command.h"

namespace humanoid_wbc {

class PartCommandQueue {
 public:
  // OVERRIDE aborts the running and queued commands ("replaced by <id>") and runs this one next;
  // QUEUE appends it (reported queued) when a command runs, else runs it next.
  void submit(const PartCommand& command, std::vector<CommandStatusUpdate>* updates);

  // The command that runs (nullptr when none). started() tells whether the executor began it.
  const PartCommand* active() const { return active_.empty() ? nullptr : &active_.front(); }
  bool started() const { return started_; }
  void markStarted() { started_ = true; }

  // The running command ended (its final status is reported by the caller); the next queued
  // command becomes active, not yet started.
  void finishActive();

  // Aborts the command `id` (running or queued), or all when id is empty. True when any was.
  bool abort(const std::string& id, const std::string& reason, std::vector<CommandStatusUpdate>* updates);

  size_t queuedCount() const { return queued_.size(); }
  const std::deque<PartCommand>& queued() const { return queued_; }  // in the order they will run

 private:
  std::deque<PartCommand> active_;  // zero or one
  std::deque<PartCommand> queued_;
  bool started_ = false;
};

}  // namespace humanoid_wbc
