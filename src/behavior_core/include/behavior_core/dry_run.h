#pragma once
// A dry run: the real tree executor in automatic mode on simulated time at the real tick rate.
// Action leaves succeed after their nominal duration, conditions at once, flow leaves (goto,
// checkpoint) run for real; chosen leaves fail in their first executions.

#include <map>
#include <ostream>
#include <string>

#include "behavior_core/behavior_tree.h"
#include "behavior_core/node_type_registry.h"

namespace behavior_core {

// Leaf name -> how many of its first executions fail (at the end of its nominal duration).
class FailurePlan {
 public:
  void add(const std::string& leaf_name, int count) { remaining_[leaf_name] += count; }
  // Consumes one planned failure of this leaf, if any is left.
  bool takeFailure(const std::string& leaf_name);

 private:
  std::map<std::string, int> remaining_;
};

// Executors for a dry run; registry, plan and robot (offline_robot.h: no robot behind it) must
// outlive the tree.
BehaviorTree::ExecutorFactory makeDryRunExecutorFactory(const NodeTypeRegistry& registry, FailurePlan& plan,
                                                        RobotContext& robot);

struct DryRunOptions {
  double tick_rate_hz = 60.0;
  double max_time_s = 600.0;
  bool concurrency = true;
};

enum class DryRunOutcome { Done, Halted, TimedOut };

// Runs the tree until the sequence completes, a failure halts it, or max_time passes, printing one
// JSON object per event to trace.
DryRunOutcome runDryRun(BehaviorTree& tree, const DryRunOptions& options, std::ostream& trace);

}  // namespace behavior_core
