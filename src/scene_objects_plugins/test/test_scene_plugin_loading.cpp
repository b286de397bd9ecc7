// What this package exports loads by name through pluginlib: the object types, the SceneAction
// node type (beside the other packages' types) and the ROS scene provider the executor names.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <set>

#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/scene_provider.h>
#include <pluginlib/class_loader.hpp>

#include "scene_objects_plugins/object_type_list.h"
#include "scene_objects_plugins/plugin_object_type_registry.h"
#include "scene_objects_plugins/scene.h"

using namespace scene_objects_plugins;

TEST(PluginLoading, ObjectTypesLoadByNameAndMakeAWorkingScene) {
  PluginSceneObjectTypeRegistry types;
  EXPECT_TRUE(types.loadErrors().empty()) << types.loadErrors().front();
#define FIND_OBJECT_TYPE(JsonName, ObjectClass) ASSERT_NE(types.find(#JsonName), nullptr) << types.knownTypesText();
  SCENE_OBJECTS_PLUGINS_OBJECT_TYPES(FIND_OBJECT_TYPE)
#undef FIND_OBJECT_TYPE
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

// The one list (object_type_list.h), the built-in registry and pluginlib's XML name the same types.
TEST(PluginLoading, TheObjectTypesXmlDeclaresExactlyTheListedTypes) {
  std::set<std::string> listed;
#define LIST_OBJECT_TYPE(JsonName, ObjectClass) listed.insert(#JsonName);
  SCENE_OBJECTS_PLUGINS_OBJECT_TYPES(LIST_OBJECT_TYPE)
#undef LIST_OBJECT_TYPE
  std::ifstream xml(OBJECT_TYPES_XML);
  ASSERT_TRUE(xml) << OBJECT_TYPES_XML;
  const std::string text((std::istreambuf_iterator<char>(xml)), std::istreambuf_iterator<char>());
  std::set<std::string> declared;
  const std::regex pattern(R"re(<class name="(\w+)" type="scene_objects_plugins::(\w+)Type")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it) {
    EXPECT_EQ((*it)[1].str(), (*it)[2].str()) << "lookup name and class differ";
    declared.insert((*it)[1].str());
  }
  EXPECT_EQ(declared, listed);
  const auto builtin = builtinObjectTypes().typeNames();
  EXPECT_EQ(std::set<std::string>(builtin.begin(), builtin.end()), listed);
}

TEST(PluginLoading, SceneActionIsANodeType) {
  behavior_core::PluginNodeTypeRegistry registry;
  ASSERT_NE(registry.find("SceneAction"), nullptr) << registry.knownTypesText();
}

TEST(PluginLoading, TheRosSceneIsASceneProvider) {
  pluginlib::ClassLoader<behavior_core::SceneProvider> loader("behavior_core", "behavior_core::SceneProvider");
  EXPECT_TRUE(loader.isClassAvailable("scene_objects_plugins/RosScene"));
}
