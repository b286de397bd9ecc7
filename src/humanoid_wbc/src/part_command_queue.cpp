#include "humanoid_wbc/part_command_queue.h"

namespace humanoid_wbc {
namespace {

CommandStatusUpdate aborted(const std::string& id, const std::string& reason) {
  CommandStatusUpdate update;
  update.command_id = id;
  update.state = CommandState::Aborted;
  update.reason = reason;
  return update;
}

}  // namespace

void PartCommandQueue::submit(const PartCommand& command, std::vector<CommandStatusUpdate>* updates) {
  if (!command.queue) {
    abort("", "replaced by " + command.id, updates);
    active_.push_back(command);
    started_ = false;
    return;
  }
  if (active_.empty()) {
    active_.push_back(command);
    started_ = false;
    return;
  }
  queued_.push_back(command);
  CommandStatusUpdate update;
  update.command_id = command.id;
  update.state = CommandState::Queued;
  updates->push_back(update);
}

void PartCommandQueue::finishActive() {
  active_.clear();
  started_ = false;
  if (!queued_.empty()) {
    active_.push_back(queued_.front());
    queued_.pop_front();
  }
}

bool PartCommandQueue::abort(const std::string& id, const std::string& reason,
                             std::vector<CommandStatusUpdate>* updates) {
  bool any = false;
  for (auto it = queued_.begin(); it != queued_.end();) {
    if (id.empty() || it->id == id) {
      updates->push_back(aborted(it->id, reason));
      it = queued_.erase(it);
      any = true;
    } else {
      ++it;
    }
  }
  if (!active_.empty() && (id.empty() || active_.front().id == id)) {
    updates->push_back(aborted(active_.front().id, reason));
    active_.clear();
    started_ = false;
    any = true;
    // A stopped part holds where it is; queued commands of a single stop stay dropped only if
    // they were named, so the next one may run.
    if (!queued_.empty()) {
      active_.push_back(queued_.front());
      queued_.pop_front();
    }
  }
  return any;
}

}  // namespace humanoid_wbc
