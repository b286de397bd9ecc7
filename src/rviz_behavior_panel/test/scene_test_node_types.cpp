#include "scene_test_node_types.h"

#include <behavior_core/node_executor.h>
#include <behavior_core/node_type.h>
#include <pluginlib/class_list_macros.hpp>

namespace panel_test_nodes {

class TimedExecutor : public behavior_core::NodeExecutor {
 public:
  using NodeExecutor::NodeExecutor;
  behavior_core::LeafResult start(behavior_core::ExecutionContext& context) override {
    started_ = context.now();
    return poll(context);
  }
  behavior_core::LeafResult poll(behavior_core::ExecutionContext& context) override {
    const double duration = static_cast<const TimedDefinition&>(state().definition()).duration;
    return context.now() - started_ >= duration ? behavior_core::LeafResult::Succeeded
                                                : behavior_core::LeafResult::Running;
  }

 private:
  double started_ = 0.0;
};

using HandPoseType = behavior_core::NodeTypeOf<HandPoseDefinition, TimedExecutor>;
using WalkType = behavior_core::NodeTypeOf<WalkDefinition, TimedExecutor>;
using ScrewType = behavior_core::NodeTypeOf<ScrewDefinition, TimedExecutor>;
using ShapeType = behavior_core::NodeTypeOf<ShapeDefinition, TimedExecutor>;

}  // namespace panel_test_nodes

PLUGINLIB_EXPORT_CLASS(panel_test_nodes::HandPoseType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(panel_test_nodes::WalkType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(panel_test_nodes::ScrewType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(panel_test_nodes::ShapeType, behavior_core::NodeType)
