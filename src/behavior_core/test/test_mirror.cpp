// Mirroring left <-> right through the field declarations: sides and names swap, poses reflect
// across the parent frame's x-z plane, joint angles go through the mirror table, record lists
// mirror column by column, and mirroring twice gives back the original bytes.
#include <gtest/gtest.h>

#include <behavior_core/behavior_files.h>
#include <behavior_core/mirror.h>
#include <behavior_core/record_list_field.h>

#include "temp_behaviors_root.h"
#include "test_node_types.h"

using namespace behavior_core;

namespace {

struct Step {
  std::string side = "left";
  double x = 0.0;
  double y = 0.0;
  double yaw_deg = 0.0;
  void declareColumns(FieldSet& columns) {
    columns.declare("side", &side).oneOf({"left", "right"}).mirrored(MirrorRule::SwapSides);
    columns.declare("x", &x, Unit::Meters);
    columns.declare("y", &y, Unit::Meters).mirrored(MirrorRule::Negate);
    columns.declare("yawDeg", &yaw_deg, Unit::Degrees).mirrored(MirrorRule::Negate);
  }
};

class MirroredGrasp : public ActionDefinition {
 public:
  MirroredGrasp() {
    fields().declare("side", &side).oneOf({"left", "right"}).mirrored(MirrorRule::SwapSides);
    fields().declare("parentFrame", &parent_frame).as(FieldKind::FrameName);
    fields().declare("y", &y, Unit::Meters).mirrored(MirrorRule::Negate);
    fields().declare("pitchDeg", &pitch_deg, Unit::Degrees);
    fields().declare("yawDeg", &yaw_deg, Unit::Degrees).range(-180, 180).mirrored(MirrorRule::Negate);
    fields().declare("axisPose", &axis_pose, Unit::Meters).optional().mirrored(MirrorRule::Pose);
    fields().declare("jointAnglesDeg", &joint_angles, Unit::Degrees).optional().mirroredByTable("arm");
    fields().declare("footsteps", &steps).optional();
  }
  std::string side = "left";
  std::string parent_frame = "world";
  double y = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;
  std::vector<double> axis_pose;
  std::vector<double> joint_angles;
  std::vector<Step> steps;
};

const char* kRightHanded = R"({
  "type": "Sequence",
  "name": "Open right door",
  "children": [
    {
      "type": "Grasp",
      "name": "Grasp right lever",
      "executeAfter": "Previous",
      "side": "right",
      "parentFrame": "right_palm_frame",
      "y": 0.25,
      "pitchDeg": 30.0,
      "yawDeg": -12.5,
      "axisPose": [
        0.1,
        -0.2,
        0.3,
        10.0,
        20.0,
        0.0
      ],
      "jointAnglesDeg": [
        10.0,
        -20.0,
        30.0,
        -40.0,
        5.0,
        6.0,
        7.0
      ],
      "footsteps": [
        {
          "side": "left",
          "x": 0.3,
          "y": 0.1,
          "yawDeg": 15.0
        }
      ]
    },
    {
      "type": "Grasp",
      "name": "Upright after Grasp right lever",
      "executeAfter": "Grasp right lever",
      "side": "left",
      "parentFrame": "door_lever",
      "y": 0.0,
      "pitchDeg": 0.0,
      "yawDeg": 0.0,
      "axisPose": [],
      "jointAnglesDeg": [],
      "footsteps": []
    }
  ]
}
)";

class Mirror : public ::testing::Test {
 protected:
  void SetUp() override {
    test_support::registerTestTypes(registry);
    registry.add<MirroredGrasp, test_support::InstantExecutor>("Grasp");
    table.joint_signs["arm"] = {1, -1, -1, 1, -1, 1, -1};
  }
  NodeDefinition::Ptr parse(const std::string& text) {
    auto loaded = BehaviorFiles(root.path(), registry).parse(text, "inline");
    EXPECT_TRUE(loaded.ok());
    return loaded.root;
  }
  std::string serialize(const NodeDefinition& node) { return BehaviorFiles(root.path(), registry).serialize(node); }
  StaticNodeTypeRegistry registry;
  test_support::TempBehaviorsRoot root;
  MirrorTable table;
};

}  // namespace

TEST(SwapSides, SwapsWordsAndCamelCasePartsOnly) {
  EXPECT_EQ(swapSides("left_palm_frame"), "right_palm_frame");
  EXPECT_EQ(swapSides("GraspLeftLever then RIGHT"), "GraspRightLever then LEFT");
  EXPECT_EQ(swapSides("Open right door, left hand"), "Open left door, right hand");
  EXPECT_EQ(swapSides("Upright bright leftover Rightmost"), "Upright bright leftover Rightmost");
  EXPECT_EQ(swapSides(swapSides("x_left2_Right")), "x_left2_Right");
}

TEST_F(Mirror, SwapsSidesReflectsPosesAndMapsJointAngles) {
  auto tree = parse(kRightHanded);
  std::vector<std::string> kept;
  ASSERT_EQ(mirrorSubtree(*tree, table, &kept), "");
  EXPECT_TRUE(kept.empty());
  EXPECT_EQ(tree->name, "Open left door");
  auto& grasp = static_cast<MirroredGrasp&>(*tree->children()[0]);
  EXPECT_EQ(grasp.name, "Grasp left lever");
  EXPECT_EQ(grasp.side, "left");
  EXPECT_EQ(grasp.parent_frame, "left_palm_frame");
  EXPECT_DOUBLE_EQ(grasp.y, -0.25);
  EXPECT_DOUBLE_EQ(grasp.pitch_deg, 30.0);
  EXPECT_DOUBLE_EQ(grasp.yaw_deg, 12.5);
  EXPECT_EQ(grasp.axis_pose, (std::vector<double>{0.1, 0.2, 0.3, -10.0, 20.0, 0.0}));
  EXPECT_EQ(grasp.joint_angles, (std::vector<double>{10.0, 20.0, -30.0, -40.0, -5.0, 6.0, -7.0}));
  ASSERT_EQ(grasp.steps.size(), 1u);
  EXPECT_EQ(grasp.steps[0].side, "right");
  EXPECT_DOUBLE_EQ(grasp.steps[0].y, -0.1);
  EXPECT_DOUBLE_EQ(grasp.steps[0].yaw_deg, -15.0);
  auto& after = *tree->children()[1];
  EXPECT_EQ(after.name, "Upright after Grasp left lever");
  EXPECT_EQ(after.executeAfter, "Grasp left lever");
  EXPECT_EQ(static_cast<MirroredGrasp&>(after).parent_frame, "door_lever");
}

TEST_F(Mirror, TwiceGivesBackTheOriginalBytes) {
  auto tree = parse(kRightHanded);
  ASSERT_EQ(serialize(*tree), kRightHanded);
  ASSERT_EQ(mirrorSubtree(*tree, table), "");
  const std::string once = serialize(*tree);
  EXPECT_NE(once, kRightHanded);
  EXPECT_EQ(once.find("-0.0"), std::string::npos) << once;
  auto reloaded = parse(once);
  ASSERT_EQ(mirrorSubtree(*reloaded, table), "");
  EXPECT_EQ(serialize(*reloaded), kRightHanded);
}

TEST_F(Mirror, AMissingJointGroupChangesNothingAndNamesTheNodeAndField) {
  auto tree = parse(kRightHanded);
  MirrorTable empty;
  std::string error = mirrorSubtree(*tree, empty);
  EXPECT_NE(error.find("Grasp right lever"), std::string::npos) << error;
  EXPECT_NE(error.find("jointAnglesDeg"), std::string::npos) << error;
  EXPECT_NE(error.find("'arm'"), std::string::npos) << error;
  EXPECT_EQ(serialize(*tree), kRightHanded);
}

TEST_F(Mirror, AJointListOfTheWrongLengthIsRefused) {
  std::string text = kRightHanded;
  text.replace(text.find("        7.0\n"), 12, "        7.0,\n        8.0\n");
  auto tree = parse(text);
  std::string error = mirrorSubtree(*tree, table);
  EXPECT_NE(error.find("has 8 joint angles"), std::string::npos) << error;
  EXPECT_EQ(serialize(*tree), text);
}

TEST_F(Mirror, RecordListsReportTheBadElementWhenRead) {
  std::string text = kRightHanded;
  text.replace(text.find("\"yawDeg\": 15.0"), 14, "\"yawDeg\": \"15\"");
  auto loaded = BehaviorFiles(root.path(), registry).parse(text, "inline");
  ASSERT_FALSE(loaded.ok());
  bool named = false;
  for (const auto& problem : loaded.problems)
    named = named || problem.message.find("element 0 'yawDeg'") != std::string::npos;
  EXPECT_TRUE(named);
}
