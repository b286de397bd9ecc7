// One camera image into the scene (scene_image_update.h), as perception hands it over: the
// synthetic door image gives two centroids, a Door set up on them sits on the spindle, the
// image's cloud is there for the shape count; a cloud that is not organized and a mask of the
// wrong size give named reasons and nothing else.
#include <gtest/gtest.h>

#include "scene_objects_plugins/object_type_registry.h"
#include "scene_objects_plugins/scene_image_update.h"
#include "synthetic_door_image.h"

using namespace scene_objects_plugins;

TEST(SceneImageUpdate, ADoorImageSetsUpADoorOnTheSpindle) {
  scene_test::DoorImage image = scene_test::doorImage(320, 180);
  ASSERT_EQ(image.detections.detections.size(), 2u);
  Scene scene(builtinObjectTypes());
  double stamp = 10.0;
  for (int i = 0; i < 15; ++i, stamp += 0.1) {
    const SceneImageResult result = updateSceneFromImage(scene, scene_test::imageInput(image, stamp));
    ASSERT_EQ(result.cloud_error, "");
    ASSERT_EQ(result.detections, 2u) << result.first_reason;
  }
  const auto detections = scene.persistentDetections(stamp);
  ASSERT_EQ(detections.size(), 2u);
  for (const auto& d : detections) EXPECT_TRUE(d.stable) << d.detection.class_name;
  ASSERT_EQ(scene.setupObject("Door", "door", scene_test::kDoorImageFields, stamp), "");
  for (const auto& frame : scene.frames())
    if (frame.object == "door" && frame.part.empty())
      EXPECT_LT((frame.pose_in_world.translation() - scene_test::kDoorImageSpindle).norm(), 0.02);
  // The image's cloud was handed over: a sphere on the panel's face holds points.
  behavior_core::ShapeQuery query;
  query.shape = "sphere";
  query.radius = 0.1;
  query.frame = "scene/door";
  behavior_core::ShapeQueryResult count;
  EXPECT_EQ(scene.countPointsInShape(query, stamp, count), "");
  EXPECT_GT(count.points, 100u);
}

TEST(SceneImageUpdate, AnUnorganizedCloudAndAWrongMaskAreNamed) {
  scene_test::DoorImage image = scene_test::doorImage(320, 180);
  Scene scene(builtinObjectTypes());
  scene_test::DoorImage flat = image;
  flat.cloud.width *= flat.cloud.height;
  flat.cloud.height = 1;
  flat.cloud.row_step = flat.cloud.width * flat.cloud.point_step;
  SceneImageResult result = updateSceneFromImage(scene, scene_test::imageInput(flat, 1.0));
  EXPECT_NE(result.cloud_error.find("organized"), std::string::npos) << result.cloud_error;
  EXPECT_EQ(result.detections, 0u);
  EXPECT_TRUE(scene.persistentDetections(1.0).empty());
  image.detections.detections[0].mask.width += 1;  // no longer the box's size
  result = updateSceneFromImage(scene, scene_test::imageInput(image, 1.1));
  EXPECT_EQ(result.cloud_error, "");
  EXPECT_EQ(result.detections, 1u);
  EXPECT_EQ(result.without_centroid, 1u);
  EXPECT_NE(result.first_reason.find("mask"), std::string::npos) << result.first_reason;
}
