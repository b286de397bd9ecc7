#pragma once
// Runs a BehaviorTree with the paper's semantics (not a textbook Behavior Tree):
//  - the whole tree is one sequence of its leaves in depth-first order;
//  - the root holds the next execution index between ticks;
//  - every node is updated every tick, then, while automatic execution is on (or once per manual
//    step request), the leaf at the next index is triggered if it can execute, and the index
//    advances; leaves that finish at once are handled in the same tick;
//  - with concurrency enabled a leaf waits only for its executeAfter leaf, else for every leaf;
//  - a failed leaf outside a fallback's try stops automatic execution and becomes next;
//  - a fallback's try is its first concurrent group; its catch waits for the whole try, and is
//    skipped when every try leaf succeeded;
//  - a goto makes its target's first leaf next.

#include <cstdint>
#include <string>
#include <vector>

#include "behavior_core/behavior_tree.h"
#include "behavior_core/node_executor.h"

namespace behavior_core {

// Told of every execution event, in order; the dry run prints them, the executor node logs them.
class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  virtual void onStart(double /*t*/, const NodeState& /*leaf*/) {}
  virtual void onFinish(double /*t*/, const NodeState& /*leaf*/, bool /*succeeded*/) {}
  virtual void onGoto(double /*t*/, const NodeState& /*leaf*/, int /*target_index*/) {}
  // A failure stopped automatic execution.
  virtual void onHalted(double /*t*/, const NodeState& /*leaf*/) {}
  // Automatic execution reached the end of the sequence with nothing executing.
  virtual void onSequenceComplete(double /*t*/) {}
};

class TreeExecutor {
 public:
  explicit TreeExecutor(BehaviorTree& tree) : tree_(tree) {}

  void setObserver(ExecutionObserver* observer) { observer_ = observer; }
  void tick(double now);
  // Halts every executing leaf (stop all, or before the tree is replaced).
  void haltAll(double now);
  // Halts the executing leaves under node (before it is removed).
  void haltSubtree(NodeState& node, double now);

  bool anyExecuting() const;
  // Index of the leaf an executeAfter names for leaf i: -1 for Beginning. Valid after a tick.
  int executeAfterIndex(int leaf_index) const { return leaf_info_[leaf_index].execute_after; }

 private:
  enum class LastResult : std::uint8_t { None, Succeeded, Failed };
  struct LeafInfo {
    int execute_after = -1;  // -1: Beginning
    bool in_try = false;     // failure tolerated: it belongs to some fallback's try
    bool triggered_this_tick = false;
    LastResult last = LastResult::None;
    std::string execute_after_problem;  // non-empty when executeAfter names no earlier leaf
  };
  struct FallbackInfo {
    int first_leaf = 0;
    int first_catch = 0;  // == end when there is no catch
    int end = 0;          // one past the last leaf
  };
  class Context;

  void refreshDerivedInfo();
  void finish(double now, NodeState& leaf, LeafResult result);
  // Moves the next index past catches whose try succeeded; false while a try is still running.
  bool settleNextIndex();
  bool mayTrigger(int index, bool manual) const;
  void trigger(Context& context, NodeState& leaf);
  void updateFlags();

  BehaviorTree& tree_;
  ExecutionObserver* observer_ = nullptr;
  std::uint64_t derived_revision_ = ~std::uint64_t{0};
  std::vector<LeafInfo> leaf_info_;
  std::vector<FallbackInfo> fallbacks_;
  std::vector<NodeState*> update_order_;
  std::vector<NodeId> previous_leaf_ids_;
  int pending_goto_ = -1;
  int executing_count_ = 0;
};

}  // namespace behavior_core
