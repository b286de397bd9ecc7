#pragma once
// One loaded behavior: the definition tree, its runtime instance tree with stable node ids, and
// the root controls that robot and operators both write.

#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "behavior_core/node_executor.h"
#include "behavior_core/node_state.h"

namespace behavior_core {

// Root fields written by both the robot and operators.
struct RootControls {
  bool automaticExecution = false;
  int nextExecutionIndex = 0;
  bool manualStepRequested = false;
  bool concurrencyEnabled = true;
  bool previewMode = false;
  bool resetFailuresRequested = false;
};

class BehaviorTree {
 public:
  // Creates the robot-side executor of a new state; empty on the operator side.
  using ExecutorFactory = std::function<std::unique_ptr<NodeExecutor>(NodeState&)>;

  BehaviorTree() = default;
  explicit BehaviorTree(NodeDefinition::Ptr root_definition, ExecutorFactory factory = {});

  // Replaces the whole tree. Ids keep counting up: they are never reused within one tree's life.
  void reset(NodeDefinition::Ptr root_definition);
  void setExecutorFactory(ExecutorFactory factory) { executor_factory_ = std::move(factory); }

  // Call after any change to children lists or to fields that name other nodes.
  // States are matched to definitions again; unchanged nodes keep their ids.
  void rebuild();
  // Bumped by rebuild() and markDefinitionsChanged(); lets caches know when to recompute.
  std::uint64_t revision() const { return revision_; }
  void markDefinitionsChanged() { ++revision_; }

  // Operator replicas mirror the robot's ids: the nodes, depth-first, take these ids.
  // Returns false (and changes nothing) when the count differs.
  bool adoptIds(const std::vector<NodeId>& depth_first_ids, NodeId next_free_id);

  NodeState* root() const { return root_.get(); }
  const NodeDefinition::Ptr& rootDefinition() const { return root_definition_; }
  NodeState* find(NodeId id) const;
  // The first node in depth-first order with that name, or null.
  NodeState* findByName(const std::string& name) const;
  // Leaves in depth-first order; leaf i has leaf.index == i.
  const std::vector<NodeState*>& leaves() const { return leaves_; }
  // Every node, depth-first, parents before children.
  const std::vector<NodeState*>& nodes() const { return nodes_; }
  NodeId nextFreeId() const { return next_id_; }

  RootControls& controls() { return controls_; }
  const RootControls& controls() const { return controls_; }

 private:
  std::unique_ptr<NodeState> instantiate(
      const NodeDefinition::Ptr& definition, NodeState* parent,
      std::unordered_map<const NodeDefinition*, std::vector<std::unique_ptr<NodeState>>>& pool);
  void index();

  NodeDefinition::Ptr root_definition_;
  std::unique_ptr<NodeState> root_;
  ExecutorFactory executor_factory_;
  NodeId next_id_ = 1;
  std::uint64_t revision_ = 0;
  std::vector<NodeState*> leaves_;
  std::vector<NodeState*> nodes_;
  std::unordered_map<NodeId, NodeState*> by_id_;
  RootControls controls_;
};

}  // namespace behavior_core
