#pragma once
// The runtime instance of a definition: identity and status. This is what operators mirror.
// A definition shared by two file references has one state per place it appears in the tree.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "behavior_core/node_definition.h"

namespace behavior_core {

using NodeId = std::uint32_t;
constexpr NodeId kInvalidNodeId = 0;

enum class LogLevel : std::uint8_t { Debug = 0, Info = 1, Warn = 2, Error = 3 };

struct LogEntry {
  double time = 0.0;
  LogLevel level = LogLevel::Info;
  std::string text;
};

// A fixed ring of the most recent messages; old ones are overwritten, nothing allocates per tick.
class LogRing {
 public:
  static constexpr std::size_t kCapacity = 8;
  void push(double time, LogLevel level, std::string text);
  std::size_t size() const { return size_; }
  // Oldest first.
  std::vector<LogEntry> entries() const;

 private:
  std::array<LogEntry, kCapacity> ring_{};
  std::size_t next_ = 0;
  std::size_t size_ = 0;
};

class NodeExecutor;

// Robot-owned status of a leaf, mirrored one way to operators.
struct LeafStatus {
  int index = -1;  // position in the depth-first leaf order
  bool isNextForExecution = false;
  bool canExecute = true;
  std::string cannotExecuteReason;
  bool isExecuting = false;
  bool hasFailed = false;
};

class NodeState {
 public:
  // Out of line, with the destructor: NodeExecutor is only declared here.
  NodeState(NodeId id, NodeDefinition::Ptr definition, NodeState* parent);
  ~NodeState();
  NodeState(const NodeState&) = delete;
  NodeState& operator=(const NodeState&) = delete;

  NodeId id() const { return id_; }
  // Only BehaviorTree::adoptIds: a replica takes the robot's ids.
  void setId(NodeId id) { id_ = id; }
  NodeDefinition& definition() const { return *definition_; }
  const NodeDefinition::Ptr& definitionPtr() const { return definition_; }
  NodeState* parent() const { return parent_; }
  void setParent(NodeState* parent) { parent_ = parent; }
  bool isLeaf() const { return definition_->isLeaf(); }

  std::vector<std::unique_ptr<NodeState>>& children() { return children_; }
  const std::vector<std::unique_ptr<NodeState>>& children() const { return children_; }

  // True while the node, or a leaf under it, is executing or next for execution.
  bool isActive = false;
  LeafStatus leaf;
  LogRing log;

  // Robot side only; null in operator replicas.
  NodeExecutor* executor() const { return executor_.get(); }
  void setExecutor(std::unique_ptr<NodeExecutor> executor);

  void setCanExecute(bool can_execute, std::string reason = {}) {
    leaf.canExecute = can_execute;
    if (leaf.cannotExecuteReason != reason) leaf.cannotExecuteReason = std::move(reason);
  }

 private:
  NodeId id_;
  NodeDefinition::Ptr definition_;
  NodeState* parent_;
  std::vector<std::unique_ptr<NodeState>> children_;
  std::unique_ptr<NodeExecutor> executor_;
};

}  // namespace behavior_core
