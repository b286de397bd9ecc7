#include "behavior_core/behavior_tree.h"

#include "behavior_core/node_executor.h"

namespace behavior_core {

namespace {

// Old states by definition, in depth-first order, so places of a shared definition keep their order.
using StatePool = std::unordered_map<const NodeDefinition*, std::vector<std::unique_ptr<NodeState>>>;

// Detaches every state of a subtree into the pool, keyed by definition, so rebuild can reuse them.
void detachInto(std::unique_ptr<NodeState> state, StatePool& pool) {
  std::vector<std::unique_ptr<NodeState>> children = std::move(state->children());
  state->children().clear();
  auto& bucket = pool[&state->definition()];
  bucket.push_back(std::move(state));
  for (auto& child : children) detachInto(std::move(child), pool);
}

}  // namespace

BehaviorTree::BehaviorTree(NodeDefinition::Ptr root_definition, ExecutorFactory factory)
    : executor_factory_(std::move(factory)) {
  reset(std::move(root_definition));
}

void BehaviorTree::reset(NodeDefinition::Ptr root_definition) {
  root_.reset();
  root_definition_ = std::move(root_definition);
  controls_.nextExecutionIndex = 0;
  rebuild();
}

void BehaviorTree::rebuild() {
  StatePool pool;
  if (root_) detachInto(std::move(root_), pool);
  if (root_definition_) root_ = instantiate(root_definition_, nullptr, pool);
  // Whatever is left in the pool was removed from the tree and is destroyed here.
  index();
  ++revision_;
}

std::unique_ptr<NodeState> BehaviorTree::instantiate(const NodeDefinition::Ptr& definition, NodeState* parent,
                                                     StatePool& pool) {
  std::unique_ptr<NodeState> state;
  // Prefer the state that had the same parent, so a shared definition keeps each place's id.
  std::unique_ptr<NodeState>* chosen = nullptr;
  if (auto bucket = pool.find(definition.get()); bucket != pool.end()) {
    for (auto& candidate : bucket->second) {
      if (!candidate) continue;
      if (chosen == nullptr) chosen = &candidate;
      if (candidate->parent() == parent) {
        chosen = &candidate;
        break;
      }
    }
  }
  if (chosen != nullptr) {
    state = std::move(*chosen);
    state->setParent(parent);
  } else {
    state = std::make_unique<NodeState>(next_id_++, definition, parent);
    if (executor_factory_) state->setExecutor(executor_factory_(*state));
  }
  for (const auto& child : definition->children()) state->children().push_back(instantiate(child, state.get(), pool));
  return state;
}

void BehaviorTree::index() {
  leaves_.clear();
  nodes_.clear();
  by_id_.clear();
  if (!root_) return;
  std::vector<NodeState*> stack{root_.get()};
  while (!stack.empty()) {
    NodeState* node = stack.back();
    stack.pop_back();
    nodes_.push_back(node);
    by_id_[node->id()] = node;
    if (node->isLeaf()) {
      node->leaf.index = static_cast<int>(leaves_.size());
      leaves_.push_back(node);
    }
    for (auto it = node->children().rbegin(); it != node->children().rend(); ++it) stack.push_back(it->get());
  }
}

bool BehaviorTree::adoptIds(const std::vector<NodeId>& depth_first_ids, NodeId next_free_id) {
  if (depth_first_ids.size() != nodes_.size()) return false;
  by_id_.clear();
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    nodes_[i]->setId(depth_first_ids[i]);
    by_id_[depth_first_ids[i]] = nodes_[i];
  }
  next_id_ = next_free_id;
  return true;
}

NodeState* BehaviorTree::find(NodeId id) const {
  auto it = by_id_.find(id);
  return it == by_id_.end() ? nullptr : it->second;
}

NodeState* BehaviorTree::findByName(const std::string& name) const {
  for (NodeState* node : nodes_)
    if (node->definition().name == name) return node;
  return nullptr;
}

}  // namespace behavior_core
