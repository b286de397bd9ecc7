// ShapeContainsCondition through the real tree executor and the real scene: a camera cloud of a
// wall with a red patch, a sphere posed in a frame the scene resolves (a tf2 frame, a scene
// object); success and failure by count and mean HSV with the figures in the log; a failed check
// halts the sequence; no cloud, a stale cloud, no intrinsics and an unknown frame fail with why.
#include <gtest/gtest.h>

#include "scene_objects_plugins/scene.h"
#include "scene_test_support.h"
#include "scene_tree_run.h"

using scene_objects_plugins::ImageCloud;
using scene_objects_plugins::Scene;
using scene_test::lastLog;
using scene_test::SceneTreeRun;

namespace {
const scene_objects_plugins::PinholeIntrinsics kCamera{112.0, 112.0, 159.5, 89.5};

// The camera at the origin looking along world +x (scene_test::cameraLookingAlongX, 1.5 m up); a
// wall 2 m ahead, red within 0.2 m of the optical axis, grey elsewhere.
std::shared_ptr<ImageCloud> wallCloud(double stamp, bool intrinsics = true) {
  auto cloud = std::make_shared<ImageCloud>();
  cloud->stamp = stamp;
  cloud->camera_in_world = scene_test::cameraLookingAlongX();
  if (intrinsics) cloud->intrinsics = kCamera;
  auto& organized = cloud->organized;
  organized.width = 320;
  organized.height = 180;
  for (int v = 0; v < 180; ++v)
    for (int u = 0; u < 320; ++u) {
      const Eigen::Vector3f p((u - kCamera.cx) / kCamera.fx * 2.0f, (v - kCamera.cy) / kCamera.fy * 2.0f, 2.0f);
      organized.points.push_back(p);
      const bool red = p.head<2>().norm() < 0.2f;
      for (std::uint8_t c : {red ? 200 : 120, red ? 30 : 120, red ? 30 : 120}) organized.rgb.push_back(c);
    }
  return cloud;
}

// The wall's center in world is (2, 0, 1.5); "pelvis" sits at (0, 0, 1) as tf2 would give it.
Scene& sceneWithFrames(Scene& scene) {
  scene.setFrameLookup([](const std::string& frame, Eigen::Isometry3d& pose) -> std::string {
    if (frame != "pelvis") return "tf2: no frame " + frame;
    pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0, 0, 1);
    return "";
  });
  return scene;
}

std::string sphereAt(double x, double z, const std::string& extra = "", int min_points = 50) {
  return R"({"type": "ShapeContainsCondition", "name": "Red ahead", "shape": "sphere", "parentFrame": "pelvis", "x": )" +
         std::to_string(x) + R"(, "z": )" + std::to_string(z) + R"(, "radius": 0.15, "minPoints": )" +
         std::to_string(min_points) + extra + "}";
}
const char* kAfter = R"({"type": "SceneAction", "name": "After", "operation": "clear"})";
}  // namespace

TEST(ShapeContainsCondition, SucceedsWithTheCountAndColorInItsLog) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  sceneWithFrames(scene).setCloud(wallCloud(0.0));
  SceneTreeRun run(scene, sphereAt(2.0, 0.5, R"(, "minHsv": [0, 150, 100], "maxHsv": [10, 255, 255])") + "," + kAfter);
  run.run(0.0, 0.3);
  EXPECT_FALSE(run.leaf(0).leaf.hasFailed) << lastLog(run.leaf(0));
  EXPECT_NE(lastLog(run.leaf(0)).find("points in the sphere (wanted 50 to any), mean HSV (0, "), std::string::npos)
      << lastLog(run.leaf(0));
  EXPECT_FALSE(run.leaf(1).leaf.hasFailed);  // the sequence went on
}

TEST(ShapeContainsCondition, FailsOnCountOrColorAndHaltsTheSequence) {
  for (const std::string& leaf : {sphereAt(1.0, 0.5),                                   // empty space
                                  sphereAt(2.0, 0.5, R"(, "maxPoints": 10)", 0),        // too many
                                  sphereAt(2.0, 0.5, R"(, "minHsv": [100, 0, 0])")}) {  // not blue
    Scene scene(scene_objects_plugins::builtinObjectTypes());
    sceneWithFrames(scene).setCloud(wallCloud(0.0));
    SceneTreeRun run(scene, leaf + "," + kAfter);
    run.run(0.0, 0.5);
    EXPECT_TRUE(run.leaf(0).leaf.hasFailed) << leaf;
    EXPECT_NE(lastLog(run.leaf(0)).find("points in the sphere"), std::string::npos) << lastLog(run.leaf(0));
    EXPECT_FALSE(run.leaf(1).leaf.hasFailed);
    EXPECT_EQ(run.leaf(1).log.entries().size(), 0u) << "the leaf after a failed check ran";
  }
}

TEST(ShapeContainsCondition, FailsWithWhyWhenItCannotCount) {
  struct Case {
    std::shared_ptr<ImageCloud> cloud;
    std::string leaf, reason;
  };
  for (const Case& c : std::vector<Case>{
           {nullptr, sphereAt(2.0, 0.5), "no camera cloud yet"},
           {wallCloud(-3.0), sphereAt(2.0, 0.5), "the camera cloud is 3.0 s old (at most 0.5 s)"},
           {wallCloud(0.0, false), sphereAt(2.0, 0.5), "no camera intrinsics yet (camera_info)"},
           {wallCloud(0.0), R"({"type": "ShapeContainsCondition", "name": "Red ahead", "parentFrame": "hand"})",
            "the shape's frame 'hand': no scene object 'hand', and tf2: no frame hand"}}) {
    Scene scene(scene_objects_plugins::builtinObjectTypes());
    sceneWithFrames(scene);
    if (c.cloud) scene.setCloud(c.cloud);
    SceneTreeRun run(scene, c.leaf);
    run.run(0.0, 0.3);
    EXPECT_TRUE(run.leaf(0).leaf.hasFailed);
    EXPECT_EQ(lastLog(run.leaf(0)), c.reason);
  }
}

TEST(ShapeContainsCondition, WithoutPerceptionItSaysSo) {
  behavior_core::EmptyScene scene;
  SceneTreeRun run(scene, sphereAt(2.0, 0.5));
  run.run(0.0, 0.3);
  EXPECT_EQ(lastLog(run.leaf(0)), "cannot count points in a shape (this process runs no perception)");
}

TEST(ShapeContainsCondition, BadBoundsCannotExecute) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  SceneTreeRun run(scene, sphereAt(2.0, 0.5, R"(, "minHsv": [1, 2])"));
  run.run(0.0, 0.3);
  EXPECT_FALSE(run.leaf(0).leaf.canExecute);
  EXPECT_EQ(run.leaf(0).leaf.cannotExecuteReason, "minHsv and maxHsv are [h, s, v] or []");
}
