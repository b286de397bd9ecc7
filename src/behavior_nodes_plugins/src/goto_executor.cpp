#include "goto_executor.h"

namespace behavior_nodes_plugins {

behavior_core::LeafResult GotoExecutor::start(behavior_core::ExecutionContext& context) {
  std::string error;
  if (!context.requestGoto(definition().target, error)) {
    log(context, behavior_core::LogLevel::Error, "goto failed: " + error);
    return behavior_core::LeafResult::Failed;
  }
  log(context, behavior_core::LogLevel::Info, "going to '" + definition().target + "'");
  return behavior_core::LeafResult::Succeeded;
}

}  // namespace behavior_nodes_plugins
