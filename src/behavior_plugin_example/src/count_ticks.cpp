#include "behavior_plugin_example/count_ticks.h"

#include <pluginlib/class_list_macros.hpp>

namespace behavior_plugin_example {

behavior_core::LeafResult CountTicksExecutor::start(behavior_core::ExecutionContext&) {
  counted_ = 0;
  return behavior_core::LeafResult::Running;
}

behavior_core::LeafResult CountTicksExecutor::poll(behavior_core::ExecutionContext&) {
  return ++counted_ >= definition().ticks ? behavior_core::LeafResult::Succeeded : behavior_core::LeafResult::Running;
}

}  // namespace behavior_plugin_example

PLUGINLIB_EXPORT_CLASS(behavior_plugin_example::CountTicksType, behavior_core::NodeType)
