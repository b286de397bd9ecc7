// The plugins of this package: the built-in scene object types and the SceneAction node type
// (scene_objects_plugins.xml). The ROS scene provider exports itself (src/ros/ros_scene_provider.cpp).
#include <pluginlib/class_list_macros.hpp>

#include "scene_objects_plugins/approach_table.h"
#include "scene_objects_plugins/composite_frame.h"
#include "scene_objects_plugins/detected_object.h"
#include "scene_objects_plugins/door_object.h"
#include "scene_objects_plugins/scene_action.h"
#include "scene_objects_plugins/shape_contains_condition.h"

namespace scene_objects_plugins {
using DetectedObjectType = SceneObjectTypeOf<DetectedObject>;
using CompositeFrameType = SceneObjectTypeOf<CompositeFrame>;
using ApproachTableType = SceneObjectTypeOf<ApproachTable>;
using DoorType = SceneObjectTypeOf<DoorObject>;
}  // namespace scene_objects_plugins

PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::DetectedObjectType, scene_objects_plugins::SceneObjectType)
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::CompositeFrameType, scene_objects_plugins::SceneObjectType)
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::ApproachTableType, scene_objects_plugins::SceneObjectType)
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::DoorType, scene_objects_plugins::SceneObjectType)
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::SceneActionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::ShapeContainsConditionType, behavior_core::NodeType)
