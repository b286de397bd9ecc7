// The control and action types load by name through pluginlib and get JSON I/O from their field declarations.
#include "tree_runner.h"

using namespace behavior_nodes_plugins::test_support;

TEST(PluginLoading, EveryTypeIsRegisteredWithItsRole) {
  const auto& plugins = registry().plugins();
  EXPECT_TRUE(plugins.loadErrors().empty());
  struct Expected {
    const char* name;
    behavior_core::NodeRole role;
  };
  for (auto [name, role] : {Expected{"Sequence", NodeRole::Control}, Expected{"Fallback", NodeRole::Control},
                            Expected{"Goto", NodeRole::Flow}, Expected{"Checkpoint", NodeRole::Flow},
                            Expected{"Wait", NodeRole::Action}, Expected{"WalkAction", NodeRole::Action},
                            Expected{"ArmAction", NodeRole::Action}, Expected{"ScrewPrimitiveAction", NodeRole::Action},
                            Expected{"HandAction", NodeRole::Action}, Expected{"NeckAction", NodeRole::Action},
                            Expected{"SpineAction", NodeRole::Action}, Expected{"PelvisAction", NodeRole::Action},
                            Expected{"LegAction", NodeRole::Action}}) {
    auto definition = plugins.createDefinition(name);
    ASSERT_NE(definition, nullptr) << name;
    EXPECT_EQ(definition->role(), role) << name;
    EXPECT_EQ(definition->typeName(), name);
  }
  EXPECT_EQ(plugins.createDefinition("Fallback")->controlSemantics(), ControlSemantics::TryCatch);
  EXPECT_EQ(plugins.createDefinition("Sequence")->controlSemantics(), ControlSemantics::Sequence);
  EXPECT_EQ(plugins.createDefinition("NoSuchType"), nullptr);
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
