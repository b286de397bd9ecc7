#pragma once
// Between sync records and their messages. Message stamps are in the sender's clock.

#include <behavior_msgs/ModificationRecord.h>

#include "behavior_core/sync/modification_record.h"

namespace behavior_core::sync {

inline behavior_msgs::ModificationRecord toMessage(const ModificationRecord& record) {
  behavior_msgs::ModificationRecord message;
  message.writer_id = record.writer;
  message.number = record.number;
  message.stamp.fromSec(record.stamp > 0.0 ? record.stamp : 0.0);
  return message;
}

// clock_offset: the sender's clock minus ours.
inline ModificationRecord fromMessage(const behavior_msgs::ModificationRecord& message, double clock_offset) {
  return {message.writer_id, message.number, message.stamp.toSec() - clock_offset};
}

inline std::uint8_t statusBits(const NodeState& node) {
  std::uint8_t bits = 0;
  if (node.isActive) bits |= 1;
  if (node.leaf.isNextForExecution) bits |= 2;
  if (node.leaf.canExecute) bits |= 4;
  if (node.leaf.isExecuting) bits |= 8;
  if (node.leaf.hasFailed) bits |= 16;
  return bits;
}

}  // namespace behavior_core::sync
