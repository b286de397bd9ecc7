#include "behavior_core/dry_run.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "behavior_core/tree_executor.h"

namespace behavior_core {

bool FailurePlan::takeFailure(const std::string& leaf_name) {
  auto it = remaining_.find(leaf_name);
  if (it == remaining_.end() || it->second <= 0) return false;
  --it->second;
  return true;
}

namespace {

constexpr double kTimeEpsilon = 1e-9;

// Stands in for a leaf's executor in a dry run. Flow leaves keep their real executor.
class SimulatedLeafExecutor : public NodeExecutor {
 public:
  SimulatedLeafExecutor(NodeState& state, RobotContext& robot, std::unique_ptr<NodeExecutor> real, FailurePlan& plan)
      : NodeExecutor(state, robot), real_(std::move(real)), plan_(plan) {}

  void update(ExecutionContext& context) override {
    if (state().definition().role() == NodeRole::Flow && real_) real_->update(context);
  }

  LeafResult start(ExecutionContext& context) override {
    const NodeDefinition& definition = state().definition();
    will_fail_ = plan_.takeFailure(definition.name);
    switch (definition.role()) {
      case NodeRole::Action: started_at_ = context.now(); return poll(context);
      case NodeRole::Flow:
        if (will_fail_) return LeafResult::Failed;
        return real_ ? real_->start(context) : LeafResult::Succeeded;
      default: return will_fail_ ? LeafResult::Failed : LeafResult::Succeeded;
    }
  }

  LeafResult poll(ExecutionContext& context) override {
    if (state().definition().role() == NodeRole::Flow) return real_ ? real_->poll(context) : LeafResult::Succeeded;
    if (context.now() - started_at_ + kTimeEpsilon < state().definition().nominalDuration()) return LeafResult::Running;
    return will_fail_ ? LeafResult::Failed : LeafResult::Succeeded;
  }

  void halt(ExecutionContext& context) override {
    if (real_ && state().definition().role() == NodeRole::Flow) real_->halt(context);
  }

 private:
  std::unique_ptr<NodeExecutor> real_;
  FailurePlan& plan_;
  bool will_fail_ = false;
  double started_at_ = 0.0;
};

class TracePrinter : public ExecutionObserver {
 public:
  explicit TracePrinter(std::ostream& out) : out_(out) {}
  void onStart(double t, const NodeState& leaf) override { leafEvent(t, "start", leaf); }
  void onFinish(double t, const NodeState& leaf, bool ok) override { leafEvent(t, ok ? "success" : "failure", leaf); }
  void onGoto(double t, const NodeState& leaf, int target) override {
    leafEvent(t, "goto", leaf, ", \"target\": " + std::to_string(target));
  }
  void onHalted(double t, const NodeState& leaf) override {
    halted = true;
    halted_line_ = line(t, "halted", &leaf, "");
  }
  void onSequenceComplete(double) override { complete = true; }

  void finishHalted() { out_ << halted_line_ << std::endl; }
  void event(double t, const char* name) { out_ << line(t, name, nullptr, "") << std::endl; }

  bool halted = false;
  bool complete = false;

 private:
  void leafEvent(double t, const char* name, const NodeState& leaf, const std::string& extra = "") {
    out_ << line(t, name, &leaf, extra) << '\n';
  }
  static std::string line(double t, const char* name, const NodeState* leaf, const std::string& extra) {
    nlohmann::json time = std::round(t * 1000.0) / 1000.0;
    std::string text = "{\"t\": " + time.dump() + ", \"event\": \"" + name + "\"";
    if (leaf != nullptr)
      text += ", \"leaf\": " + std::to_string(leaf->leaf.index) +
              ", \"name\": " + nlohmann::json(leaf->definition().name).dump();
    return text + extra + "}";
  }
  std::ostream& out_;
  std::string halted_line_;
};

}  // namespace

BehaviorTree::ExecutorFactory makeDryRunExecutorFactory(const NodeTypeRegistry& registry, FailurePlan& plan,
                                                        RobotContext& robot) {
  return [real_factory = makeExecutorFactory(registry, robot), &plan, &robot](NodeState& state) {
    std::unique_ptr<NodeExecutor> real = real_factory(state);
    if (!state.isLeaf()) return real;
    return std::unique_ptr<NodeExecutor>(std::make_unique<SimulatedLeafExecutor>(state, robot, std::move(real), plan));
  };
}

DryRunOutcome runDryRun(BehaviorTree& tree, const DryRunOptions& options, std::ostream& trace) {
  TreeExecutor executor(tree);
  TracePrinter printer(trace);
  executor.setObserver(&printer);
  tree.controls().automaticExecution = true;
  tree.controls().concurrencyEnabled = options.concurrency;
  // Integer ticks keep simulated time exact at any tick rate.
  for (long tick = 0;; ++tick) {
    double t = static_cast<double>(tick) / options.tick_rate_hz;
    executor.tick(t);
    if (printer.halted) {
      printer.finishHalted();
      return DryRunOutcome::Halted;
    }
    if (printer.complete) {
      printer.event(t, "done");
      return DryRunOutcome::Done;
    }
    if (t >= options.max_time_s) {
      printer.event(t, "timeout");
      return DryRunOutcome::TimedOut;
    }
  }
}

}  // namespace behavior_core
