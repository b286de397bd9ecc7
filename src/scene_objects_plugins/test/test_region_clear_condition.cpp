// RegionClearCondition through the real tree executor and the real scene with an occupancy map
// fed synthetic room clouds: a region where a person stands fails with the count and where, one
// beside it passes, the person gone it passes; no map, no cloud, a stale map and an unknown frame
// fail with why.
#include <gtest/gtest.h>

#include <regex>

#include "scene_objects_plugins/scene.h"
#include "scene_tree_run.h"
#include "synthetic_room_cloud.h"

using scene_objects_plugins::OccupancyMap;
using scene_objects_plugins::Scene;
using scene_test::lastLog;
using scene_test::roomCloud;
using scene_test::SceneTreeRun;

namespace {

std::string regionAt(double y, const std::string& frame = "world") {
  return R"({"type": "RegionClearCondition", "name": "Doorway clear", "shape": "box", "parentFrame": ")" + frame +
         R"(", "x": 2.0, "y": )" + std::to_string(y) + R"(, "z": 1.0, "sizeX": 0.6, "sizeY": 0.8, "sizeZ": 1.4})";
}

void withWorldFrame(Scene& scene) {
  scene.setFrameLookup([](const std::string& frame, Eigen::Isometry3d& pose) -> std::string {
    if (frame != "world") return "tf2: no frame " + frame;
    pose = Eigen::Isometry3d::Identity();
    return "";
  });
}

}  // namespace

TEST(RegionClearCondition, APersonInTheRegionFailsItAndItsAbsencePassesIt) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  withWorldFrame(scene);
  scene.setOccupancyMap(std::make_shared<OccupancyMap>());
  for (int i = 0; i < 3; ++i) scene.setCloud(roomCloud(0.1 * i, true));

  SceneTreeRun blocked(scene, regionAt(0.0));
  blocked.run(0.25, 0.5);
  EXPECT_TRUE(blocked.leaf(0).leaf.hasFailed);
  // One at the person's front face, x = 1.8 on a voxel boundary: 1.77 or 1.82, whichever rounding gives.
  EXPECT_TRUE(
      std::regex_search(lastLog(blocked.leaf(0)),
                        std::regex(R"(^\d+ occupied voxels in the box \(at most 0\), one at \(1\.(77|78|82|83), )")))
      << lastLog(blocked.leaf(0));

  SceneTreeRun beside(scene, regionAt(1.2));
  beside.run(0.25, 0.5);
  EXPECT_FALSE(beside.leaf(0).leaf.hasFailed) << lastLog(beside.leaf(0));
  EXPECT_EQ(lastLog(beside.leaf(0)), "the box is clear: no occupied voxel");

  for (int i = 0; i < 15; ++i) scene.setCloud(roomCloud(1.0 + 0.1 * i, false));
  SceneTreeRun gone(scene, regionAt(0.0));
  gone.run(2.45, 3.0);
  EXPECT_FALSE(gone.leaf(0).leaf.hasFailed) << lastLog(gone.leaf(0));
}

TEST(RegionClearCondition, FailsWithWhyWhenItCannotTell) {
  Scene without_map(scene_objects_plugins::builtinObjectTypes());
  withWorldFrame(without_map);
  without_map.setCloud(roomCloud(0.0, true));
  SceneTreeRun no_map(without_map, regionAt(0.0));
  no_map.run(0.1, 0.5);
  EXPECT_EQ(lastLog(no_map.leaf(0)), "cannot check occupancy: the scene keeps no occupancy map");

  Scene scene(scene_objects_plugins::builtinObjectTypes());
  withWorldFrame(scene);
  scene.setOccupancyMap(std::make_shared<OccupancyMap>());
  SceneTreeRun no_cloud(scene, regionAt(0.0));
  no_cloud.run(0.1, 0.5);
  EXPECT_EQ(lastLog(no_cloud.leaf(0)), "no camera cloud in the occupancy map yet");

  scene.setCloud(roomCloud(0.1, true));
  SceneTreeRun stale(scene, regionAt(1.2));
  stale.run(5.1, 5.5);
  EXPECT_EQ(lastLog(stale.leaf(0)), "the occupancy map's newest cloud is 5.0 s old (at most 1.0 s)");

  SceneTreeRun unknown(scene, regionAt(0.0, "doorway"));
  unknown.run(0.1, 0.5);
  EXPECT_NE(lastLog(unknown.leaf(0)).find("the shape's frame 'doorway'"), std::string::npos)
      << lastLog(unknown.leaf(0));
  EXPECT_TRUE(unknown.leaf(0).leaf.hasFailed);
}
