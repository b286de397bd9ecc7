#include "behavior_core/tree_executor.h"

#include <unordered_map>

#include "behavior_core/execute_after.h"

namespace behavior_core {

namespace {

// Leaf index range [first, end) of a subtree; leaves of a subtree are contiguous depth-first.
void leafRange(const NodeState& node, int& first, int& end) {
  if (node.isLeaf()) {
    if (first < 0) first = node.leaf.index;
    end = node.leaf.index + 1;
    return;
  }
  for (const auto& child : node.children()) leafRange(*child, first, end);
}

}  // namespace

class TreeExecutor::Context : public ExecutionContext {
 public:
  Context(TreeExecutor& owner, double now) : owner_(owner), now_(now) {}
  double now() const override { return now_; }
  bool requestGoto(const std::string& node_name, std::string& error) override {
    NodeState* target = owner_.tree_.findByName(node_name);
    if (target == nullptr) {
      error = "no node named '" + node_name + "'";
      return false;
    }
    int first = -1, end = -1;
    leafRange(*target, first, end);
    if (first < 0) {
      error = "node '" + node_name + "' has no leaves to go to";
      return false;
    }
    owner_.pending_goto_ = first;
    return true;
  }

 private:
  TreeExecutor& owner_;
  double now_;
};

void TreeExecutor::refreshDerivedInfo() {
  const auto& leaves = tree_.leaves();
  const int n = static_cast<int>(leaves.size());

  // Results of past executions follow their node through edits that move it.
  std::unordered_map<NodeId, LastResult> previous;
  for (std::size_t i = 0; i < leaf_info_.size() && i < previous_leaf_ids_.size(); ++i)
    previous[previous_leaf_ids_[i]] = leaf_info_[i].last;

  leaf_info_.assign(n, LeafInfo{});
  executing_count_ = 0;
  for (int i = 0; i < n; ++i) {
    LeafInfo& info = leaf_info_[i];
    auto found = previous.find(leaves[i]->id());
    if (found != previous.end()) info.last = found->second;
    if (leaves[i]->leaf.isExecuting) ++executing_count_;

    ExecuteAfterTarget after =
        resolveExecuteAfter(leaves[i]->definition().executeAfter, i,
                            [&leaves](int j) -> const std::string& { return leaves[j]->definition().name; });
    info.execute_after = after.index;
    info.execute_after_problem = std::move(after.problem);
  }

  fallbacks_.clear();
  for (NodeState* node : tree_.nodes()) {
    if (node->isLeaf() || node->definition().controlSemantics() != ControlSemantics::TryCatch) continue;
    FallbackInfo fallback;
    int first = -1, end = -1;
    leafRange(*node, first, end);
    if (first < 0) continue;
    fallback.first_leaf = first;
    fallback.end = end;
    // The try is the first concurrent group: the first leaf and the leaves that follow it
    // without waiting for anything inside the fallback.
    int catch_start = first + 1;
    while (catch_start < end && leaf_info_[catch_start].execute_after < first) ++catch_start;
    fallback.first_catch = catch_start;
    for (int i = first; i < catch_start; ++i) leaf_info_[i].in_try = true;
    fallbacks_.push_back(fallback);
  }

  update_order_.clear();
  for (NodeState* node : tree_.nodes())
    if (node->executor() != nullptr) update_order_.push_back(node);
  previous_leaf_ids_.clear();
  for (NodeState* leaf : leaves) previous_leaf_ids_.push_back(leaf->id());
  derived_revision_ = tree_.revision();
}

void TreeExecutor::tick(double now) {
  Context context(*this, now);
  if (tree_.revision() != derived_revision_) refreshDerivedInfo();
  RootControls& controls = tree_.controls();
  const auto& leaves = tree_.leaves();
  const int n = static_cast<int>(leaves.size());

  if (controls.resetFailuresRequested) {
    for (NodeState* leaf : leaves) leaf->leaf.hasFailed = false;
    controls.resetFailuresRequested = false;
  }
  for (LeafInfo& info : leaf_info_) info.triggered_this_tick = false;

  // Every node is updated every tick; executing leaves report progress.
  for (NodeState* node : update_order_) {
    NodeExecutor* executor = node->executor();
    executor->update(context);
    if (node->leaf.isExecuting) {
      LeafResult result = executor->poll(context);
      if (result != LeafResult::Running) finish(now, *node, result);
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!leaf_info_[i].execute_after_problem.empty())
      leaves[i]->setCanExecute(false, leaf_info_[i].execute_after_problem);
  }

  if (controls.nextExecutionIndex < 0) controls.nextExecutionIndex = 0;
  if (controls.nextExecutionIndex > n) controls.nextExecutionIndex = n;

  if (controls.automaticExecution) {
    while (controls.automaticExecution && settleNextIndex() && controls.nextExecutionIndex < n &&
           mayTrigger(controls.nextExecutionIndex, false)) {
      trigger(context, *leaves[controls.nextExecutionIndex]);
    }
    if (controls.automaticExecution && controls.nextExecutionIndex >= n && executing_count_ == 0) {
      controls.automaticExecution = false;
      if (observer_) observer_->onSequenceComplete(now);
    }
  } else {
    bool settled = settleNextIndex();
    if (controls.manualStepRequested && settled && controls.nextExecutionIndex < n &&
        mayTrigger(controls.nextExecutionIndex, true)) {
      trigger(context, *leaves[controls.nextExecutionIndex]);
    }
  }
  controls.manualStepRequested = false;
  updateFlags();
}

bool TreeExecutor::settleNextIndex() {
  int& next = tree_.controls().nextExecutionIndex;
  const auto& leaves = tree_.leaves();
  bool moved = true;
  while (moved) {
    moved = false;
    for (const FallbackInfo& fallback : fallbacks_) {
      if (fallback.first_catch != next || fallback.first_catch >= fallback.end) continue;
      bool all_succeeded = true;
      for (int i = fallback.first_leaf; i < fallback.first_catch; ++i) {
        if (leaves[i]->leaf.isExecuting) return false;  // the catch waits for the whole try
        all_succeeded = all_succeeded && leaf_info_[i].last == LastResult::Succeeded;
      }
      if (all_succeeded) {
        next = fallback.end;
        moved = true;
        break;
      }
    }
  }
  return true;
}

bool TreeExecutor::mayTrigger(int index, bool manual) const {
  const NodeState& leaf = *tree_.leaves()[index];
  const LeafInfo& info = leaf_info_[index];
  // A leaf triggered twice in one tick is a loop of instant leaves; it resumes next tick.
  if (leaf.leaf.isExecuting || !leaf.leaf.canExecute || info.triggered_this_tick) return false;
  if (manual) return true;
  if (!tree_.controls().concurrencyEnabled) return executing_count_ == 0;
  return info.execute_after < 0 || !tree_.leaves()[info.execute_after]->leaf.isExecuting;
}

void TreeExecutor::trigger(Context& context, NodeState& leaf) {
  RootControls& controls = tree_.controls();
  const int index = leaf.leaf.index;
  LeafInfo& info = leaf_info_[index];
  info.triggered_this_tick = true;
  info.last = LastResult::None;
  leaf.leaf.hasFailed = false;
  leaf.leaf.isExecuting = true;
  ++executing_count_;
  controls.nextExecutionIndex = index + 1;
  pending_goto_ = -1;
  if (observer_) observer_->onStart(context.now(), leaf);

  LeafResult result = leaf.executor() ? leaf.executor()->start(context) : LeafResult::Succeeded;
  if (pending_goto_ >= 0) {
    controls.nextExecutionIndex = pending_goto_;
    if (observer_) observer_->onGoto(context.now(), leaf, pending_goto_);
    pending_goto_ = -1;
  }
  if (result != LeafResult::Running) finish(context.now(), leaf, result);
}

void TreeExecutor::finish(double now, NodeState& leaf, LeafResult result) {
  RootControls& controls = tree_.controls();
  LeafInfo& info = leaf_info_[leaf.leaf.index];
  leaf.leaf.isExecuting = false;
  --executing_count_;
  const bool succeeded = result == LeafResult::Succeeded;
  info.last = succeeded ? LastResult::Succeeded : LastResult::Failed;
  if (observer_) observer_->onFinish(now, leaf, succeeded);
  if (succeeded) return;
  leaf.leaf.hasFailed = true;
  leaf.log.push(now, LogLevel::Error, info.in_try ? "failed in a fallback's try" : "failed");
  if (info.in_try) return;
  controls.nextExecutionIndex = leaf.leaf.index;
  if (controls.automaticExecution) {
    controls.automaticExecution = false;
    if (observer_) observer_->onHalted(now, leaf);
  }
}

void TreeExecutor::haltAll(double now) {
  Context context(*this, now);
  for (NodeState* leaf : tree_.leaves()) {
    if (!leaf->leaf.isExecuting) continue;
    if (leaf->executor()) leaf->executor()->halt(context);
    leaf->leaf.isExecuting = false;
    leaf->log.push(now, LogLevel::Warn, "halted");
  }
  executing_count_ = 0;
  updateFlags();
}

void TreeExecutor::haltSubtree(NodeState& node, double now) {
  if (node.isLeaf()) {
    if (!node.leaf.isExecuting) return;
    Context context(*this, now);
    if (node.executor()) node.executor()->halt(context);
    node.leaf.isExecuting = false;
    node.log.push(now, LogLevel::Warn, "halted");
    --executing_count_;
    return;
  }
  for (auto& child : node.children()) haltSubtree(*child, now);
}

bool TreeExecutor::anyExecuting() const { return executing_count_ > 0; }

void TreeExecutor::updateFlags() {
  const RootControls& controls = tree_.controls();
  const auto& leaves = tree_.leaves();
  const int next = controls.nextExecutionIndex;
  // The next concurrent group: the leaf at the next index and the ones after it that wait for
  // nothing at or after that index (only the first when concurrency is off).
  const int n = static_cast<int>(leaves.size());
  int group_end = next < n ? next + 1 : n;
  if (controls.concurrencyEnabled)
    while (group_end < n && leaf_info_[group_end].execute_after < next) ++group_end;
  for (int i = 0; i < n; ++i) leaves[i]->leaf.isNextForExecution = i >= next && i < group_end;
  const auto& nodes = tree_.nodes();
  for (NodeState* node : nodes)
    node->isActive = node->isLeaf() && (node->leaf.isExecuting || node->leaf.isNextForExecution);
  for (auto it = nodes.rbegin(); it != nodes.rend(); ++it)
    if ((*it)->isActive && (*it)->parent()) (*it)->parent()->isActive = true;
}

}  // namespace behavior_core
