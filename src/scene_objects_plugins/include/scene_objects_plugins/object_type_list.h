#pragma once
// The scene object types this package provides, listed once: builtinObjectTypes() registers each
// directly, plugin_exports.cpp exports each to pluginlib as <JsonName>Type, and
// test_scene_plugin_loading checks that scene_object_types.xml declares exactly these classes.
//
// X(JsonName, ObjectClass): JsonName is what a behavior's SceneAction names in objectType.
#define SCENE_OBJECTS_PLUGINS_OBJECT_TYPES(X) \
  X(DetectedObject, DetectedObject)           \
  X(CompositeFrame, CompositeFrame)           \
  X(ApproachTable, ApproachTable)             \
  X(Door, DoorObject)                         \
  X(DoorFrame, DoorFrameObject)

#include "scene_objects_plugins/approach_table.h"
#include "scene_objects_plugins/composite_frame.h"
#include "scene_objects_plugins/detected_object.h"
#include "scene_objects_plugins/door_frame.h"
#include "scene_objects_plugins/door_object.h"
