#include "wait_executor.h"

namespace behavior_nodes_plugins {

behavior_core::LeafResult WaitExecutor::start(behavior_core::ExecutionContext& context) {
  started_at_ = context.now();
  return poll(context);
}

behavior_core::LeafResult WaitExecutor::poll(behavior_core::ExecutionContext& context) {
  // The tolerance absorbs tick-time rounding so a 1 s wait at 60 Hz ends on tick 60, not 61.
  constexpr double kTolerance = 1e-9;
  return context.now() - started_at_ + kTolerance >= definition().duration ? behavior_core::LeafResult::Succeeded
                                                                           : behavior_core::LeafResult::Running;
}

}  // namespace behavior_nodes_plugins
