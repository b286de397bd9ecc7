// The scene's field-name contract against the real action types of behavior_nodes_plugins: a walk's
// goal stance and footsteps, an arm's task-space goal (and none in joint space), a screw axis.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <behavior_core/definition_fields.h>
#include <behavior_core/plugin_node_type_registry.h>

#include "rviz_behavior_panel/authoring_geometry.h"

using namespace behavior_core;
using namespace rviz_behavior_panel;

namespace {

class ActionTypes : public ::testing::Test {
 protected:
  // One leaf of that type with those fields under a sequence; its geometry.
  std::optional<NodeGeometry> geometryOf(const std::string& type, const char* fields_json) {
    auto definition = registry_.createDefinition(type);
    if (!definition) {
      ADD_FAILURE() << "node type " << type << " does not load";
      return std::nullopt;
    }
    auto problems = readFields(*definition, nlohmann::ordered_json::parse(fields_json), false);
    EXPECT_TRUE(problems.empty()) << type << ": " << (problems.empty() ? "" : problems.front());
    definition->name = "leaf";
    NodeDefinition::Ptr root = registry_.createDefinition("Sequence");
    root->children().push_back(std::move(definition));
    tree_.reset(root);
    return readGeometry(*tree_.findByName("leaf"), "world");
  }
  PluginNodeTypeRegistry registry_;
  BehaviorTree tree_;
};

TEST_F(ActionTypes, AWalkShowsItsGoalStanceOrItsFootsteps) {
  auto goal =
      geometryOf("WalkAction", R"({"parentFrame": "door_lever", "mode": "goal", "x": -0.6, "y": 0.1, "yawDeg": 10})");
  ASSERT_TRUE(goal && goal->pose);
  EXPECT_TRUE(goal->stance);
  EXPECT_EQ(goal->pose->frame, "door_lever");
  EXPECT_DOUBLE_EQ(goal->pose->yaw_deg, 10);
  EXPECT_EQ(goal->pose_fields, (std::array<bool, 6>{true, true, false, false, false, true}));

  auto steps = geometryOf("WalkAction", R"({"parentFrame": "door_lever", "mode": "footsteps",
      "footsteps": [{"side": "left", "x": -0.5, "y": 0.1, "yawDeg": 0}, {"side": "right", "x": -0.3, "y": -0.1, "yawDeg": 0}]})");
  ASSERT_TRUE(steps);
  EXPECT_FALSE(steps->pose) << "footsteps mode leaves x, y, yawDeg unused";
  ASSERT_EQ(steps->footsteps.size(), 2u);
  EXPECT_FALSE(steps->footsteps[1].left);
  EXPECT_EQ(steps->footstep_frame, "door_lever");
}

TEST_F(ActionTypes, AnArmShowsItsTaskSpaceGoalOnly) {
  auto task = geometryOf("ArmAction", R"({"side": "right", "mode": "taskspace", "parentFrame": "door_lever",
      "x": -0.1, "y": 0.0, "z": 0.05, "rollDeg": 90, "pitchDeg": 0, "yawDeg": 0})");
  ASSERT_TRUE(task && task->pose);
  EXPECT_EQ(task->side, "right");
  EXPECT_DOUBLE_EQ(task->pose->roll_deg, 90);
  EXPECT_EQ(task->pose_fields, (std::array<bool, 6>{true, true, true, true, true, true}));
  EXPECT_FALSE(geometryOf("ArmAction", R"({"side": "right", "mode": "jointspace", "parentFrame": "pelvis"})"));
}

TEST_F(ActionTypes, AScrewPrimitiveShowsItsAxis) {
  auto screw = geometryOf("ScrewPrimitiveAction", R"({"side": "right", "objectFrame": "door_hinge",
      "screwAxisPose": [0, 0, 0, 0, -90, 0], "translation": 0.0, "rotationDeg": -40})");
  ASSERT_TRUE(screw && screw->screw);
  EXPECT_EQ(screw->screw->frame, "door_hinge");
  EXPECT_DOUBLE_EQ(screw->screw->axis_pose[4], -90);
  EXPECT_DOUBLE_EQ(screw->screw->rotation_deg, -40);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
