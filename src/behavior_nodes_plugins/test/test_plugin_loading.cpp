// The control and action types load by name through pluginlib and get JSON I/O from their field declarations.
#include "tree_runner.h"

#include <fstream>
#include <regex>
#include <set>

#include "behavior_nodes_plugins/node_type_list.h"

using namespace behavior_nodes_plugins::test_support;

TEST(PluginLoading, EveryTypeIsRegisteredWithItsRole) {
  const auto& plugins = registry().plugins();
  EXPECT_TRUE(plugins.loadErrors().empty());
  struct Expected {
    const char* name;
    behavior_core::NodeRole role;
  };
  for (auto [name, role] :
       {Expected{"Sequence", NodeRole::Control}, Expected{"Fallback", NodeRole::Control},
        Expected{"Goto", NodeRole::Flow}, Expected{"Checkpoint", NodeRole::Flow}, Expected{"Wait", NodeRole::Action},
        Expected{"WalkAction", NodeRole::Action}, Expected{"ArmAction", NodeRole::Action},
        Expected{"ScrewPrimitiveAction", NodeRole::Action}, Expected{"HandAction", NodeRole::Action},
        Expected{"NeckAction", NodeRole::Action}, Expected{"SpineAction", NodeRole::Action},
        Expected{"PelvisAction", NodeRole::Action}, Expected{"LegAction", NodeRole::Action}}) {
    auto definition = plugins.createDefinition(name);
    ASSERT_NE(definition, nullptr) << name;
    EXPECT_EQ(definition->role(), role) << name;
    EXPECT_EQ(definition->typeName(), name);
  }
  EXPECT_EQ(plugins.createDefinition("Fallback")->controlSemantics(), ControlSemantics::TryCatch);
  EXPECT_EQ(plugins.createDefinition("Sequence")->controlSemantics(), ControlSemantics::Sequence);
  EXPECT_EQ(plugins.createDefinition("NoSuchType"), nullptr);
}

// The one list of node types (node_type_list.h) and pluginlib's XML name the same classes.
TEST(PluginLoading, ThePluginXmlDeclaresExactlyTheListedTypes) {
  std::set<std::string> listed;
#define LIST_TYPE(JsonName, Definition, Executor) listed.insert(#JsonName);
  BEHAVIOR_NODES_PLUGINS_TYPES(LIST_TYPE)
#undef LIST_TYPE
  std::ifstream xml(PLUGIN_XML);
  ASSERT_TRUE(xml) << PLUGIN_XML;
  const std::string text((std::istreambuf_iterator<char>(xml)), std::istreambuf_iterator<char>());
  std::set<std::string> declared;
  const std::regex pattern(R"re(<class name="(\w+)" type="behavior_nodes_plugins::(\w+)Type")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it) {
    EXPECT_EQ((*it)[1].str(), (*it)[2].str()) << "lookup name and class differ";
    declared.insert((*it)[1].str());
  }
  EXPECT_EQ(declared, listed);
  std::set<std::string> loaded;
  for (const auto& name : registry().plugins().typeNames()) loaded.insert(name);
  for (const auto& name : listed) EXPECT_TRUE(loaded.count(name)) << name << " is listed but pluginlib did not load it";
}

TEST(PluginLoading, ControlTypesRoundTripTheirFields) {
  const std::string text = R"({
  "type": "Sequence",
  "name": "Root",
  "children": [
    {
      "type": "Wait",
      "name": "Pause",
      "executeAfter": "Previous",
      "duration": 0.25
    },
    {
      "type": "Checkpoint",
      "name": "Here",
      "notes": "Named no-op.",
      "executeAfter": "Pause"
    },
    {
      "type": "Fallback",
      "name": "F",
      "children": [
        {
          "type": "Goto",
          "name": "Back",
          "executeAfter": "Previous",
          "target": "Root"
        }
      ]
    }
  ]
}
)";
  BehaviorFiles files(std::filesystem::temp_directory_path(), registry());
  LoadResult loaded = files.parse(text, "inline");
  ASSERT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
  EXPECT_EQ(files.serialize(*loaded.root), text);
}
