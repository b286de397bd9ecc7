// DoorRoute through the real tree executor and the real scene: a DoorFrame set up on the synthetic
// door's cloud; the route goes to the node for the door the frame perceives (each kind and hinge
// side), and fails with the reason for a door it has no behavior for, a missing door frame, or a
// target node that is not in the tree.
#include <gtest/gtest.h>

#include "scene_objects_plugins/scene.h"
#include "scene_tree_run.h"
#include "synthetic_door_frame.h"

using scene_objects_plugins::Scene;
using scene_test::Door;
using scene_test::lastLog;
using scene_test::SceneTreeRun;

namespace {

// The door behaviors stand in as conditions on the door frame, each named for its door.
std::string traversal(const std::string& route_fields) {
  std::string leaves = R"({"type": "DoorRoute", "name": "Route", )" + route_fields + "}";
  for (const char* door : {"Right pull door", "Left pull door", "Right push door", "Left push door"})
    leaves +=
        std::string(R"(, {"type": "ObjectStableCondition", "name": ")") + door + R"(", "objectName": "door_frame"})";
  return leaves;
}

const char* kAllFour =
    R"("rightPull": "Right pull door", "leftPull": "Left pull door", "rightPush": "Right push door", "leftPush": "Left push door")";

void setUpDoorFrame(Scene& scene, const Door& d) {
  scene.setFrameLookup(scene_test::doorFrames(d));
  scene.setCloud(scene_test::doorCloud(d, 0.005));
  ASSERT_EQ(scene.setupObject("DoorFrame", "door_frame", R"({"door": "door"})", 2.0), "");
}

// The leaves that ran: the route, then from the node it went to.
std::string ran(const SceneTreeRun& run) {
  std::string names;
  for (int i = 1; i <= 4; ++i)
    if (!lastLog(run.leaf(i)).empty()) names += (names.empty() ? "" : ", ") + run.leaf(i).definition().name;
  return names;
}

}  // namespace

TEST(DoorRoute, GoesToTheBehaviorForTheDoorTheFramePerceives) {
  const std::pair<Door, std::string> doors[] = {{Door{false, true}, "Right pull door"},
                                                {Door{false, false}, "Left pull door"},
                                                {Door{true, true}, "Right push door"},
                                                {Door{true, false}, "Left push door"}};
  for (const auto& [door, expected] : doors) {
    Scene scene(scene_objects_plugins::builtinObjectTypes());
    setUpDoorFrame(scene, door);
    SceneTreeRun run(scene, traversal(kAllFour));
    run.run(2.0, 3.0);
    EXPECT_FALSE(run.leaf(0).leaf.hasFailed) << lastLog(run.leaf(0));
    EXPECT_NE(lastLog(run.leaf(0)).find(": going to '" + expected + "'"), std::string::npos) << lastLog(run.leaf(0));
    EXPECT_EQ(ran(run).rfind(expected, 0), 0u) << "ran: " << ran(run);
  }
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  setUpDoorFrame(scene, Door{true, false});
  SceneTreeRun run(scene, traversal(kAllFour));
  run.run(2.0, 3.0);
  EXPECT_EQ(lastLog(run.leaf(0)), "left-hinged push door (open 0.0 deg): going to 'Left push door'");
}

TEST(DoorRoute, FailsWithTheReasonWhenItCannotRoute) {
  {  // no behavior for the kind it sees
    Scene scene(scene_objects_plugins::builtinObjectTypes());
    setUpDoorFrame(scene, Door{true, true});
    SceneTreeRun run(scene, traversal(R"("rightPull": "Right pull door", "leftPull": "Left pull door")"));
    run.run(2.0, 3.0);
    EXPECT_TRUE(run.leaf(0).leaf.hasFailed);
    EXPECT_EQ(lastLog(run.leaf(0)), "no behavior for a right-hinged push door (open 0.0 deg): rightPush is empty");
    EXPECT_EQ(ran(run), "");
  }
  {  // no door frame in the scene
    Scene scene(scene_objects_plugins::builtinObjectTypes());
    SceneTreeRun run(scene, traversal(kAllFour));
    run.run(2.0, 3.0);
    EXPECT_TRUE(run.leaf(0).leaf.hasFailed);
    EXPECT_EQ(lastLog(run.leaf(0)), "cannot route: no scene object 'door_frame'");
  }
  {  // an object that is no DoorFrame: it has no kind
    Scene scene(scene_objects_plugins::builtinObjectTypes());
    scene.setFrameLookup(scene_test::doorFrames(Door{}));
    ASSERT_EQ(scene.setupObject("CompositeFrame", "door_frame",
                                R"({"mode": "hybrid", "frameA": "door", "frameB": "door/hinge"})", 2.0),
              "");
    SceneTreeRun run(scene, traversal(kAllFour));
    run.run(2.0, 3.0);
    EXPECT_TRUE(run.leaf(0).leaf.hasFailed);
    EXPECT_EQ(lastLog(run.leaf(0)), "cannot route: scene object 'door_frame' (CompositeFrame) has no property 'kind'");
  }
}

TEST(DoorRoute, AFileMayLeaveAKindOutButNotNameANodeThatIsNotThere) {
  behavior_core::BehaviorFiles files(std::filesystem::temp_directory_path(), scene_test::sceneLeafTypes());
  const auto parse = [&](const std::string& route_fields) {
    return files.parse(R"({"type": "Sequence", "name": "Root", "children": [)" + traversal(route_fields) + "]}",
                       "inline");
  };
  EXPECT_TRUE(parse(R"("rightPull": "Right pull door")").ok());
  const auto dangling = parse(R"("rightPull": "Right pull door", "leftPush": "Nowhere")");
  ASSERT_FALSE(dangling.ok());
  EXPECT_NE(behavior_core::formatProblems(dangling.problems).find("field 'leftPush': no node named 'Nowhere'"),
            std::string::npos)
      << behavior_core::formatProblems(dangling.problems);
}
