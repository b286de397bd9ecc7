#pragma once
// The robot-side part of a node: the only code that commands the controller or the scene.

#include <string>

#include "behavior_core/node_state.h"
#include "behavior_core/robot_context.h"

namespace behavior_core {

enum class LeafResult { Running, Succeeded, Failed };

// What an executor may see and ask of the tree during a tick.
class ExecutionContext {
 public:
  virtual ~ExecutionContext() = default;
  // Seconds on the executor's clock (ROS time, so sim time works).
  virtual double now() const = 0;
  // Makes the named node's first leaf next for execution once the current trigger returns.
  // Returns false, with the reason in error, when no node has that name.
  virtual bool requestGoto(const std::string& node_name, std::string& error) = 0;
};

class NodeExecutor {
 public:
  // robot: the world this executor acts in (robot_context.h); it outlives the executor.
  NodeExecutor(NodeState& state, RobotContext& robot) : state_(state), robot_(robot) {}
  virtual ~NodeExecutor() = default;
  NodeExecutor(const NodeExecutor&) = delete;
  NodeExecutor& operator=(const NodeExecutor&) = delete;

  // Every node, every tick, before anything is triggered. Keep it cheap: it runs at the tick rate
  // for the whole tree. Leaves report whether they can execute through state().setCanExecute().
  virtual void update(ExecutionContext& /*context*/) {}

  // Leaves: begin executing. A leaf that finishes at once returns its result here.
  virtual LeafResult start(ExecutionContext& context) = 0;
  // Leaves: called every tick while executing, after update().
  virtual LeafResult poll(ExecutionContext& /*context*/) { return LeafResult::Succeeded; }
  // Stop what this leaf commanded (the tree was halted or replaced).
  virtual void halt(ExecutionContext& /*context*/) {}

  NodeState& state() const { return state_; }
  RobotContext& robot() const { return robot_; }

 protected:
  // Into the node's log ring (what operators see) and the process's log sink.
  void log(ExecutionContext& context, LogLevel level, std::string text) {
    robot_.log.write(level, state_.definition().name, text);
    state_.log.push(context.now(), level, std::move(text));
  }

 private:
  NodeState& state_;
  RobotContext& robot_;
};

// Base for executors of a known definition type.
template <class DefinitionT>
class TypedExecutor : public NodeExecutor {
 public:
  using NodeExecutor::NodeExecutor;
  const DefinitionT& definition() const { return static_cast<const DefinitionT&>(state().definition()); }
};

// Control nodes organize leaves; the tree executor runs their semantics.
class ControlExecutor : public NodeExecutor {
 public:
  using NodeExecutor::NodeExecutor;
  LeafResult start(ExecutionContext&) override { return LeafResult::Succeeded; }
};

// Conditions succeed or fail at once.
template <class DefinitionT>
class ConditionExecutor : public TypedExecutor<DefinitionT> {
 public:
  using TypedExecutor<DefinitionT>::TypedExecutor;
  LeafResult start(ExecutionContext& context) override {
    return evaluate(context) ? LeafResult::Succeeded : LeafResult::Failed;
  }
  virtual bool evaluate(ExecutionContext& context) = 0;
};

}  // namespace behavior_core
