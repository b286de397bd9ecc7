#include "behavior_core/node_state.h"

#include "behavior_core/node_executor.h"

namespace behavior_core {

void LogRing::push(double time, LogLevel level, std::string text) {
  LogEntry& entry = ring_[next_];
  entry.time = time;
  entry.level = level;
  entry.text = std::move(text);
  next_ = (next_ + 1) % kCapacity;
  if (size_ < kCapacity) ++size_;
}

std::vector<LogEntry> LogRing::entries() const {
  std::vector<LogEntry> out;
  out.reserve(size_);
  std::size_t first = (next_ + kCapacity - size_) % kCapacity;
  for (std::size_t i = 0; i < size_; ++i) out.push_back(ring_[(first + i) % kCapacity]);
  return out;
}

NodeState::NodeState(NodeId id, NodeDefinition::Ptr definition, NodeState* parent)
    : id_(id), definition_(std::move(definition)), parent_(parent) {}

NodeState::~NodeState() = default;

void NodeState::setExecutor(std::unique_ptr<NodeExecutor> executor) { executor_ = std::move(executor); }

}  // namespace behavior_core
