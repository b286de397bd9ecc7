#include "behavior_core/execute_after.h"

#include "behavior_core/node_definition.h"

namespace behavior_core {

ExecuteAfterTarget resolveExecuteAfter(const std::string& execute_after, int leaf_index,
                                       const std::function<const std::string&(int)>& leaf_name) {
  ExecuteAfterTarget target;
  if (execute_after == kExecuteAfterBeginning) return target;
  target.index = leaf_index - 1;
  if (execute_after.empty() || execute_after == kExecuteAfterPrevious) return target;
  target.named = true;
  for (int j = leaf_index - 1; j >= 0; --j) {
    if (leaf_name(j) == execute_after) {
      target.index = j;
      return target;
    }
  }
  target.problem = "executeAfter '" + execute_after + "' names no earlier leaf";
  return target;
}

}  // namespace behavior_core
