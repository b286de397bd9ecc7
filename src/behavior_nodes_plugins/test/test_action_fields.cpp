// The action types' declared fields: the field names others rely on (rviz markers, behavior
// files), JSON that round-trips byte for byte, and left/right mirroring as declared.
#include "tree_runner.h"

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include <behavior_core/mirror.h>

#include "behavior_nodes_plugins/screw_primitive_action_definition.h"
#include "behavior_nodes_plugins/walk_action_definition.h"

using namespace behavior_nodes_plugins::test_support;
using nlohmann::ordered_json;

namespace {

// One node of every action type, every field set away from its default, in declaration order.
const char* kAllActions = R"({"type": "Sequence", "name": "Door", "children": [
  {"type": "WalkAction", "name": "WalkToLeftSide", "executeAfter": "Previous", "parentFrame": "door_frame",
   "mode": "goal", "x": -0.6, "y": 0.25, "yawDeg": 15.0,
   "footsteps": [{"side": "left", "x": 0.1, "y": 0.1, "z": 0.0, "yawDeg": 5.0},
                 {"side": "right", "x": 0.2, "y": -0.1, "z": 0.02, "yawDeg": -5.0}],
   "swingDuration": 0.8, "transferDuration": 0.25, "avoidOccupied": false},
  {"type": "ArmAction", "name": "ReachLeftLever", "executeAfter": "Previous", "side": "left", "mode": "taskspace",
   "preset": "custom", "jointAnglesDeg": [10.0, 20.0, 30.0, -40.0, 5.0, 6.0, 7.0], "parentFrame": "door_lever",
   "x": 0.1, "y": 0.05, "z": -0.02, "rollDeg": 30.0, "pitchDeg": -10.0, "yawDeg": 45.0, "trajectoryDuration": 2.5,
   "positionTolerance": 0.02, "orientationToleranceDeg": 8.0, "holdPoseInWorld": true},
  {"type": "ScrewPrimitiveAction", "name": "TurnLever", "executeAfter": "Previous", "side": "left",
   "objectFrame": "door_lever", "screwAxisPose": [0.0, 0.05, 0.0, 0.0, 10.0, 90.0], "translation": 0.01,
   "rotationDeg": -45.0, "maxLinearSpeed": 0.15, "maxAngularSpeedDeg": 40.0, "positionTolerance": 0.04,
   "orientationToleranceDeg": 12.0, "holdPoseInWorld": false},
  {"type": "HandAction", "name": "CloseLeftHand", "executeAfter": "Previous", "side": "left", "grip": "custom",
   "jointAnglesDeg": [60.0, -50.0, 90.0, 85.0, 80.0, 75.0], "trajectoryDuration": 0.8},
  {"type": "NeckAction", "name": "LookAtLever", "executeAfter": "Beginning", "mode": "taskspace",
   "jointAnglesDeg": [20.0, -10.0], "parentFrame": "pelvis", "pitchDeg": 25.0, "yawDeg": 30.0,
   "trajectoryDuration": 1.2, "orientationToleranceDeg": 5.0},
  {"type": "SpineAction", "name": "Lean", "executeAfter": "Previous", "mode": "jointspace",
   "jointAnglesDeg": [10.0, 15.0, -5.0], "parentFrame": "pelvis", "rollDeg": 5.0, "pitchDeg": 10.0, "yawDeg": -20.0,
   "trajectoryDuration": 2.0, "orientationToleranceDeg": 6.0, "holdPoseInWorld": true},
  {"type": "PelvisAction", "name": "ShiftOverLeftFoot", "executeAfter": "Previous", "parentFrame": "left_sole_frame",
   "x": 0.0, "y": -0.1, "z": 0.85, "rollDeg": 2.0, "pitchDeg": 3.0, "yawDeg": 4.0, "trajectoryDuration": 1.5,
   "positionTolerance": 0.03, "orientationToleranceDeg": 10.0, "holdPoseInWorld": true},
  {"type": "LegAction", "name": "LiftRightLeg", "executeAfter": "Previous", "side": "right", "mode": "jointspace",
   "jointAnglesDeg": [5.0, 10.0, -60.0, 90.0, -30.0, 4.0], "parentFrame": "pelvis", "x": 0.1, "y": -0.1, "z": -0.6,
   "rollDeg": 1.0, "pitchDeg": 2.0, "yawDeg": 10.0, "trajectoryDuration": 2.0, "positionTolerance": 0.03,
   "orientationToleranceDeg": 10.0, "holdPoseInWorld": false}
]})";

// The humanoid's signs (config/robots/humanoid_mirror.yaml).
MirrorTable humanoidTable() {
  MirrorTable table;
  table.joint_signs = {{"arm", {1, -1, -1, 1, -1, 1, -1}},
                       {"hand", {1, 1, 1, 1, 1, 1}},
                       {"leg", {-1, -1, 1, 1, 1, -1}},
                       {"spine", {-1, 1, -1}},
                       {"neck", {-1, 1}}};
  return table;
}

struct Parsed {
  BehaviorFiles files{std::filesystem::temp_directory_path(), registry()};
  NodeDefinition::Ptr root;
  explicit Parsed(const std::string& text) {
    LoadResult loaded = files.parse(text, "inline");
    EXPECT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
    root = loaded.root;
  }
  std::string text() const { return files.serialize(*root); }
  ordered_json child(std::size_t i) const { return ordered_json::parse(text())["children"][i]; }
};

std::vector<std::string> declaredNames(const std::string& type) {
  std::vector<std::string> names;
  auto definition = registry().plugins().createDefinition(type);
  for (const auto& field : definition->fields().all())
    if (field->name() != "name" && field->name() != "notes" && field->name() != "executeAfter")
      names.push_back(field->name());
  return names;
}

}  // namespace

TEST(ActionFields, EveryActionTypeLoadsAsAnActionWithTheDocumentedFields) {
  using Names = std::vector<std::string>;
  const Names arm_like = {"side",
                          "mode",
                          "preset",
                          "jointAnglesDeg",
                          "parentFrame",
                          "x",
                          "y",
                          "z",
                          "rollDeg",
                          "pitchDeg",
                          "yawDeg",
                          "trajectoryDuration",
                          "positionTolerance",
                          "orientationToleranceDeg",
                          "holdPoseInWorld"};
  EXPECT_EQ(declaredNames("ArmAction"), arm_like);
  EXPECT_EQ(declaredNames("WalkAction"), (Names{"parentFrame", "mode", "x", "y", "yawDeg", "footsteps", "swingDuration",
                                                "transferDuration", "avoidOccupied"}));
  EXPECT_EQ(declaredNames("ScrewPrimitiveAction"),
            (Names{"side", "objectFrame", "screwAxisPose", "translation", "rotationDeg", "maxLinearSpeed",
                   "maxAngularSpeedDeg", "positionTolerance", "orientationToleranceDeg", "holdPoseInWorld"}));
  EXPECT_EQ(declaredNames("HandAction"), (Names{"side", "grip", "jointAnglesDeg", "trajectoryDuration"}));
  EXPECT_EQ(declaredNames("NeckAction"), (Names{"mode", "jointAnglesDeg", "parentFrame", "pitchDeg", "yawDeg",
                                                "trajectoryDuration", "orientationToleranceDeg"}));
  EXPECT_EQ(declaredNames("SpineAction"),
            (Names{"mode", "jointAnglesDeg", "parentFrame", "rollDeg", "pitchDeg", "yawDeg", "trajectoryDuration",
                   "orientationToleranceDeg", "holdPoseInWorld"}));
  EXPECT_EQ(declaredNames("PelvisAction"),
            (Names{"parentFrame", "x", "y", "z", "rollDeg", "pitchDeg", "yawDeg", "trajectoryDuration",
                   "positionTolerance", "orientationToleranceDeg", "holdPoseInWorld"}));
  Names leg = arm_like;
  leg.erase(leg.begin() + 2);  // no preset
  EXPECT_EQ(declaredNames("LegAction"), leg);
  for (const char* type : {"WalkAction", "ArmAction", "ScrewPrimitiveAction", "HandAction", "NeckAction", "SpineAction",
                           "PelvisAction", "LegAction"})
    EXPECT_EQ(registry().plugins().createDefinition(type)->role(), NodeRole::Action) << type;
}

TEST(ActionFields, FramesSidesAndFootstepsAreDeclaredWithTheirKinds) {
  auto walk = registry().plugins().createDefinition("WalkAction");
  EXPECT_EQ(walk->fields().find("parentFrame")->spec().kind, FieldKind::FrameName);
  const FieldSpec& footsteps = walk->fields().find("footsteps")->spec();
  ASSERT_EQ(footsteps.kind, FieldKind::RecordList);
  ASSERT_EQ(footsteps.columns.size(), 5u);
  EXPECT_EQ(footsteps.columns[0].mirror, MirrorRule::SwapSides);
  EXPECT_EQ(footsteps.columns[2].mirror, MirrorRule::Negate);
  auto screw = registry().plugins().createDefinition("ScrewPrimitiveAction");
  EXPECT_EQ(screw->fields().find("objectFrame")->spec().kind, FieldKind::FrameName);
  EXPECT_EQ(screw->fields().find("maxLinearSpeed")->spec().unit, Unit::MetersPerSecond);
  EXPECT_EQ(screw->fields().find("maxAngularSpeedDeg")->spec().unit, Unit::DegreesPerSecond);
  const FieldSpec& side = screw->fields().find("side")->spec();
  EXPECT_EQ(side.kind, FieldKind::Choice);
  EXPECT_EQ(side.choices, (std::vector<std::string>{"left", "right"}));
}

TEST(ActionFields, EveryFieldRoundTripsThroughJsonByteForByte) {
  Parsed original(kAllActions);
  // Written as authored: same keys, same order, same values.
  EXPECT_EQ(ordered_json::parse(original.text()), ordered_json::parse(kAllActions));
  const std::string text = original.text();
  Parsed again(text);
  EXPECT_EQ(again.text(), text);
}

TEST(ActionFields, MirroringSwapsSidesAndReflectsPosesAsDeclared) {
  Parsed parsed(kAllActions);
  ASSERT_EQ(mirrorSubtree(*parsed.root, humanoidTable()), "");
  const ordered_json walk = parsed.child(0);
  EXPECT_EQ(walk["name"], "WalkToRightSide");
  EXPECT_EQ(walk["parentFrame"], "door_frame");
  EXPECT_EQ(walk["x"], -0.6);
  EXPECT_EQ(walk["y"], -0.25);
  EXPECT_EQ(walk["yawDeg"], -15.0);
  EXPECT_EQ(walk["footsteps"][0],
            ordered_json::parse(R"({"side": "right", "x": 0.1, "y": -0.1, "z": 0.0, "yawDeg": -5.0})"));
  EXPECT_EQ(walk["footsteps"][1],
            ordered_json::parse(R"({"side": "left", "x": 0.2, "y": 0.1, "z": 0.02, "yawDeg": 5.0})"));

  const ordered_json arm = parsed.child(1);
  EXPECT_EQ(arm["side"], "right");
  EXPECT_EQ(arm["jointAnglesDeg"], ordered_json::parse("[10.0, -20.0, -30.0, -40.0, -5.0, 6.0, -7.0]"));
  EXPECT_EQ(arm["y"], -0.05);
  EXPECT_EQ(arm["x"], 0.1);
  EXPECT_EQ(arm["z"], -0.02);
  EXPECT_EQ(arm["rollDeg"], -30.0);
  EXPECT_EQ(arm["pitchDeg"], -10.0);
  EXPECT_EQ(arm["yawDeg"], -45.0);
  EXPECT_EQ(arm["parentFrame"], "door_lever");

  const ordered_json screw = parsed.child(2);
  EXPECT_EQ(screw["side"], "right");
  EXPECT_EQ(screw["screwAxisPose"], ordered_json::parse("[0.0, -0.05, 0.0, 0.0, 10.0, -90.0]"));
  EXPECT_EQ(screw["rotationDeg"], 45.0);
  EXPECT_EQ(screw["translation"], 0.01);

  EXPECT_EQ(parsed.child(3)["jointAnglesDeg"], ordered_json::parse("[60.0, -50.0, 90.0, 85.0, 80.0, 75.0]"));
  EXPECT_EQ(parsed.child(3)["name"], "CloseRightHand");
  const ordered_json neck = parsed.child(4);
  EXPECT_EQ(neck["jointAnglesDeg"], ordered_json::parse("[-20.0, -10.0]"));
  EXPECT_EQ(neck["yawDeg"], -30.0);
  EXPECT_EQ(neck["pitchDeg"], 25.0);
  const ordered_json spine = parsed.child(5);
  EXPECT_EQ(spine["jointAnglesDeg"], ordered_json::parse("[-10.0, 15.0, 5.0]"));
  EXPECT_EQ(spine["rollDeg"], -5.0);
  EXPECT_EQ(spine["yawDeg"], 20.0);
  const ordered_json pelvis = parsed.child(6);
  EXPECT_EQ(pelvis["parentFrame"], "right_sole_frame");
  EXPECT_EQ(pelvis["name"], "ShiftOverRightFoot");
  EXPECT_EQ(pelvis["y"], 0.1);
  EXPECT_EQ(pelvis["z"], 0.85);
  const ordered_json leg = parsed.child(7);
  EXPECT_EQ(leg["side"], "left");
  EXPECT_EQ(leg["jointAnglesDeg"], ordered_json::parse("[-5.0, -10.0, -60.0, 90.0, -30.0, -4.0]"));
  EXPECT_EQ(leg["y"], 0.1);
  EXPECT_EQ(leg["rollDeg"], -1.0);
  EXPECT_EQ(leg["yawDeg"], -10.0);
}

TEST(ActionFields, MirroringTwiceGivesBackTheFileByteForByte) {
  Parsed parsed(kAllActions);
  const std::string before = parsed.text();
  ASSERT_EQ(mirrorSubtree(*parsed.root, humanoidTable()), "");
  EXPECT_NE(parsed.text(), before);
  ASSERT_EQ(mirrorSubtree(*parsed.root, humanoidTable()), "");
  EXPECT_EQ(parsed.text(), before);
}

TEST(ActionFields, NominalDurationsFollowTheAuthoredMotion) {
  behavior_nodes_plugins::WalkActionDefinition walk;
  walk.mode = "footsteps";
  walk.footsteps.resize(4);
  walk.swingDuration = 1.0;
  // 0.3 s: the dry run's default transfer (dryRunWalkingLimits); corrective steps are the controller's.
  EXPECT_DOUBLE_EQ(walk.nominalDuration(), 4 * (1.0 + 0.3));
  walk.mode = "goal";
  walk.x = 2.0;
  EXPECT_DOUBLE_EQ(walk.nominalDuration(), 11 * (1.0 + 0.3));  // 10 strides of 0.2 m and a squaring step
  behavior_nodes_plugins::ScrewPrimitiveActionDefinition screw;
  screw.rotationDeg = -90.0;
  screw.maxAngularSpeedDeg = 30.0;
  screw.translation = 0.5;
  screw.maxLinearSpeed = 0.1;
  EXPECT_DOUBLE_EQ(screw.nominalDuration(), 5.0);
  EXPECT_DOUBLE_EQ(registry().plugins().createDefinition("ArmAction")->nominalDuration(), 2.0);  // trajectoryDuration
}

TEST(ActionFields, TheDoorExampleInTheReadmeIsCanonicalAndMirrorsBack) {
  const std::string path = std::string(TEST_BEHAVIORS_DIR) + "/door/RightPullDoor.json";
  std::ifstream file(path);
  ASSERT_TRUE(file.good()) << path;
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  Parsed parsed(text);
  EXPECT_EQ(parsed.text(), text);
  ASSERT_EQ(mirrorSubtree(*parsed.root, humanoidTable()), "");
  EXPECT_EQ(parsed.root->name, "LeftPullDoor");
  EXPECT_EQ(parsed.child(6)["rotationDeg"], 45.0);  // the lever turns the other way on the left
  ASSERT_EQ(mirrorSubtree(*parsed.root, humanoidTable()), "");
  EXPECT_EQ(parsed.text(), text);
}
