// The plugins of this package: the built-in scene object types (from the one list,
// object_type_list.h) and the node types SceneAction, ShapeContainsCondition, ObjectStableCondition,
// RegionClearCondition and DoorRoute
// (scene_object_types.xml, behavior_core_plugins.xml). The ROS scene provider exports itself
// (src/ros/ros_scene_provider.cpp).
#include <pluginlib/class_list_macros.hpp>

#include "scene_objects_plugins/door_route.h"
#include "scene_objects_plugins/object_stable_condition.h"
#include "scene_objects_plugins/object_type_list.h"
#include "scene_objects_plugins/region_clear_condition.h"
#include "scene_objects_plugins/scene_action.h"
#include "scene_objects_plugins/shape_contains_condition.h"

namespace scene_objects_plugins {
#define DECLARE_OBJECT_TYPE(JsonName, ObjectClass) using JsonName##Type = SceneObjectTypeOf<ObjectClass>;
SCENE_OBJECTS_PLUGINS_OBJECT_TYPES(DECLARE_OBJECT_TYPE)
#undef DECLARE_OBJECT_TYPE
}  // namespace scene_objects_plugins

#define EXPORT_OBJECT_TYPE(JsonName, ObjectClass) \
  PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::JsonName##Type, scene_objects_plugins::SceneObjectType)
SCENE_OBJECTS_PLUGINS_OBJECT_TYPES(EXPORT_OBJECT_TYPE)
#undef EXPORT_OBJECT_TYPE
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::SceneActionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::ShapeContainsConditionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::ObjectStableConditionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::RegionClearConditionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(scene_objects_plugins::DoorRouteType, behavior_core::NodeType)
