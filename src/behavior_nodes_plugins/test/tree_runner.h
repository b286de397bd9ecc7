#pragma once
// Runs inline trees with the real plugins (through pluginlib) plus two scriptable test leaves,
// at 60 Hz on simulated time, and records every execution event.

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <behavior_core/behavior_files.h>
#include <behavior_core/behavior_tree.h>
#include <behavior_core/offline_robot.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/tree_executor.h>

namespace behavior_nodes_plugins::test_support {

using namespace behavior_core;

// Succeeds or fails at once, as `result` says.
class TestConditionDefinition : public ConditionDefinition {
 public:
  TestConditionDefinition() { fields().declare("result", &result); }
  bool result = true;
};
class TestConditionExecutor : public ConditionExecutor<TestConditionDefinition> {
 public:
  using ConditionExecutor::ConditionExecutor;
  bool evaluate(ExecutionContext&) override { return definition().result; }
};

// Takes `duration`, then fails in its first `failures` executions and succeeds after that.
class TestActionDefinition : public ActionDefinition {
 public:
  TestActionDefinition() {
    fields().declare("duration", &duration, Unit::Seconds).min(0.0);
    fields().declare("failures", &failures).optional().min(0);
  }
  double duration = 1.0;
  int failures = 0;
};
class TestActionExecutor : public TypedExecutor<TestActionDefinition> {
 public:
  using TypedExecutor::TypedExecutor;
  LeafResult start(ExecutionContext& context) override {
    started_ = context.now();
    ++executions_;
    return poll(context);
  }
  LeafResult poll(ExecutionContext& context) override {
    if (context.now() - started_ + 1e-9 < definition().duration) return LeafResult::Running;
    return executions_ <= definition().failures ? LeafResult::Failed : LeafResult::Succeeded;
  }
  void halt(ExecutionContext&) override { ++halts; }
  int halts = 0;

 private:
  double started_ = 0.0;
  int executions_ = 0;
};

// The real plugin types first, then the test doubles.
class TestRegistry : public NodeTypeRegistry {
 public:
  TestRegistry() {
    extra_.add<TestConditionDefinition, TestConditionExecutor>("TestCondition");
    extra_.add<TestActionDefinition, TestActionExecutor>("TestAction");
  }
  const NodeType* find(const std::string& name) const override {
    const NodeType* type = plugins_.find(name);
    return type ? type : extra_.find(name);
  }
  std::vector<std::string> typeNames() const override {
    auto names = plugins_.typeNames();
    for (const auto& name : extra_.typeNames()) names.push_back(name);
    return names;
  }
  const PluginNodeTypeRegistry& plugins() const { return plugins_; }

 private:
  PluginNodeTypeRegistry plugins_;
  StaticNodeTypeRegistry extra_;
};

inline TestRegistry& registry() {
  static TestRegistry instance;  // pluginlib loads the libraries once per process
  return instance;
}

struct Event {
  double t;
  std::string kind;
  std::string name;
};

class TreeRunner : public ExecutionObserver {
 public:
  static constexpr double kTickRate = 60.0;

  // robot: the world the executors act in (outliving the runner); none: an offline robot.
  explicit TreeRunner(const std::string& json, RobotContext* robot = nullptr)
      : files_(std::filesystem::temp_directory_path(), registry()), executor_(tree_) {
    LoadResult loaded = files_.parse(json, "inline");
    if (!loaded.ok()) {
      ADD_FAILURE() << formatProblems(loaded.problems);
      return;
    }
    tree_.setExecutorFactory(makeExecutorFactory(registry(), robot ? *robot : offline_.context()));
    tree_.reset(loaded.root);
    executor_.setObserver(this);
  }

  BehaviorTree& tree() { return tree_; }
  TreeExecutor& executor() { return executor_; }
  RootControls& controls() { return tree_.controls(); }
  double now() const { return tick_ / kTickRate; }
  NodeState& leaf(const std::string& name) { return *tree_.findByName(name); }

  void tick() {
    executor_.tick(now());
    ++tick_;
  }
  void runFor(double seconds) {
    long end = tick_ + static_cast<long>(seconds * kTickRate + 0.5);
    while (tick_ < end) tick();
  }
  // Ticks until automatic execution turns off (end of sequence or failure), at most max_seconds.
  void runUntilStopped(double max_seconds = 60.0) {
    long end = tick_ + static_cast<long>(max_seconds * kTickRate);
    do tick();
    while (controls().automaticExecution && tick_ < end);
  }

  // "0.00 start A | 1.00 success A | ..." for readable assertions.
  std::string trace() const {
    std::ostringstream out;
    for (std::size_t i = 0; i < events.size(); ++i) {
      out << (i ? " | " : "");
      out.setf(std::ios::fixed);
      out.precision(2);
      out << events[i].t << " " << events[i].kind << " " << events[i].name;
    }
    return out.str();
  }
  // The trace without times.
  std::string order() const {
    std::string out;
    for (const auto& event : events) out += (out.empty() ? "" : " | ") + event.kind + " " + event.name;
    return out;
  }

  void onStart(double t, const NodeState& leaf) override { events.push_back({t, "start", leaf.definition().name}); }
  void onFinish(double t, const NodeState& leaf, bool ok) override {
    events.push_back({t, ok ? "success" : "failure", leaf.definition().name});
  }
  void onGoto(double t, const NodeState& leaf, int) override { events.push_back({t, "goto", leaf.definition().name}); }
  void onHalted(double t, const NodeState& leaf) override { events.push_back({t, "halted", leaf.definition().name}); }
  void onSequenceComplete(double t) override { events.push_back({t, "done", ""}); }

  std::vector<Event> events;

 private:
  OfflineRobot offline_;  // before the tree: executors hold a reference
  BehaviorFiles files_;
  BehaviorTree tree_;
  TreeExecutor executor_;
  long tick_ = 0;
};

// JSON for a test action / condition leaf.
inline std::string action(const std::string& name, double duration, const std::string& after = "Previous",
                          int failures = 0) {
  return R"({"type": "TestAction", "name": ")" + name + R"(", "executeAfter": ")" + after + R"(", "duration": )" +
         std::to_string(duration) + R"(, "failures": )" + std::to_string(failures) + "}";
}
inline std::string condition(const std::string& name, bool result, const std::string& after = "Previous") {
  return R"({"type": "TestCondition", "name": ")" + name + R"(", "executeAfter": ")" + after + R"(", "result": )" +
         (result ? "true" : "false") + "}";
}
inline std::string control(const std::string& type, const std::string& name, const std::vector<std::string>& children) {
  std::string text = R"({"type": ")" + type + R"(", "name": ")" + name + R"(", "children": [)";
  for (std::size_t i = 0; i < children.size(); ++i) text += (i ? ", " : "") + children[i];
  return text + "]}";
}
inline std::string gotoNode(const std::string& name, const std::string& target) {
  return R"({"type": "Goto", "name": ")" + name + R"(", "target": ")" + target + R"("})";
}

}  // namespace behavior_nodes_plugins::test_support
