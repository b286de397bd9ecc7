// What this package exports loads by name through pluginlib: the object types, the SceneAction
// node type (beside the other packages' types) and the ROS scene provider the executor names.
#include <gtest/gtest.h>

#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/scene_provider.h>
#include <pluginlib/class_loader.hpp>

#include "scene_objects_plugins/plugin_object_type_registry.h"
#include "scene_objects_plugins/scene.h"

using namespace scene_objects_plugins;

TEST(PluginLoading, ObjectTypesLoadByNameAndMakeAWorkingScene) {
  PluginSceneObjectTypeRegistry types;
  EXPECT_TRUE(types.loadErrors().empty()) << types.loadErrors().front();
  ASSERT_NE(types.find("DetectedObject"), nullptr) << types.knownTypesText();
  ASSERT_NE(types.find("CompositeFrame"), nullptr) << types.knownTypesText();
  ASSERT_NE(types.find("ApproachTable"), nullptr) << types.knownTypesText();
  ASSERT_NE(types.find("Door"), nullptr) << types.knownTypesText();
  Scene scene(types);
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 5; ++i)
    scene.addDetections(0.1 * i, {{"cup", 0.9, Eigen::Vector3d(0, 0, 1), nullptr}}, camera, 0.1 * i);
  EXPECT_EQ(scene.setupObject("DetectedObject", "cup", R"({"detectionClass": "cup"})", 0.5), "");
  EXPECT_EQ(scene.setupObject("CompositeFrame", "near_cup",
                              R"({"mode": "approach", "frameA": "cup", "frameB": "cup", "distance": 0.2})", 0.5),
            "cannot set up CompositeFrame 'near_cup': 'cup' and 'cup' are 0.0000 m apart on the floor: no approach "
            "direction");
}

TEST(PluginLoading, SceneActionIsANodeType) {
  behavior_core::PluginNodeTypeRegistry registry;
  ASSERT_NE(registry.find("SceneAction"), nullptr) << registry.knownTypesText();
}

TEST(PluginLoading, TheRosSceneIsASceneProvider) {
  pluginlib::ClassLoader<behavior_core::SceneProvider> loader("behavior_core", "behavior_core::SceneProvider");
  EXPECT_TRUE(loader.isClassAvailable("scene_objects_plugins/RosScene"));
}
