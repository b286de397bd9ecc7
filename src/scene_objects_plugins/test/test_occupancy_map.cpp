// The occupancy map on synthetic room clouds: a person standing in view occupies voxels where it
// stands and nowhere beside it; when the person walks away, the rays to the wall behind clear it;
// what lies beyond the keep radius is dropped as the map rolls; the shapes' containment is the count's.
#include <gtest/gtest.h>

#include "scene_objects_plugins/occupancy_map.h"
#include "synthetic_room_cloud.h"

using scene_objects_plugins::CountShape;
using scene_objects_plugins::OccupancyMap;
using scene_objects_plugins::OccupancyParams;
using scene_test::roomCloud;

namespace {

CountShape boxAt(const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  CountShape shape;
  shape.kind = CountShape::Kind::Box;
  shape.pose.translation() = center;
  shape.size = size;
  return shape;
}

// Where the person stands (its front face at x = 1.8) and a region as large beside it.
const CountShape kPersonRegion = boxAt({2.0, 0.0, 1.0}, {0.6, 0.8, 1.4});
const CountShape kBeside = boxAt({2.0, 1.2, 1.0}, {0.6, 0.8, 1.4});

}  // namespace

TEST(OccupancyMap, APersonInViewOccupiesWhereItStandsOnly) {
  OccupancyMap map;
  EXPECT_EQ(map.occupiedIn(kPersonRegion).stamp, 0.0);
  for (int i = 0; i < 3; ++i) map.insert(*roomCloud(0.1 * i, true));
  const auto person = map.occupiedIn(kPersonRegion);
  EXPECT_GT(person.occupied, 20u);
  // The front face is at x = 1.8, on a voxel boundary: either voxel's center (1.775, 1.825).
  EXPECT_NEAR(person.first.x(), 1.8, 0.03) << "the person's front face";
  EXPECT_DOUBLE_EQ(person.stamp, 0.2);
  EXPECT_EQ(map.occupiedIn(kBeside).occupied, 0u);
  // A sphere and a capsule about the same place see it too.
  CountShape sphere;
  sphere.pose.translation() = Eigen::Vector3d(1.85, 0.0, 1.0);
  sphere.radius = 0.2;
  EXPECT_GT(map.occupiedIn(sphere).occupied, 0u);
  CountShape capsule = sphere;
  capsule.kind = CountShape::Kind::Capsule;
  capsule.length = 1.0;
  EXPECT_GT(map.occupiedIn(capsule).occupied, map.occupiedIn(sphere).occupied);
}

TEST(OccupancyMap, RaysToTheWallBehindClearAPersonWhoWalkedAway) {
  OccupancyMap map;
  for (int i = 0; i < 3; ++i) map.insert(*roomCloud(0.1 * i, true));
  ASSERT_GT(map.occupiedIn(kPersonRegion).occupied, 0u);
  int looks = 0;
  while (map.occupiedIn(kPersonRegion).occupied > 0 && looks < 30) map.insert(*roomCloud(1.0 + 0.1 * looks++, false));
  EXPECT_EQ(map.occupiedIn(kPersonRegion).occupied, 0u);
  EXPECT_LE(looks, 12) << "clouds (at 10 Hz) until the region is free";
  // The wall and the floor stay.
  EXPECT_GT(map.occupiedIn(boxAt({3.5, 0.0, 1.0}, {0.2, 2.0, 1.0})).occupied, 0u);
}

TEST(OccupancyMap, VoxelsBeyondTheKeepRadiusAreDropped) {
  OccupancyParams params;
  params.keep_radius = 3.0;  // the wall is 3.5 m ahead of the camera, the person 1.8 m
  OccupancyMap map(params);
  for (int i = 0; i < 20; ++i) map.insert(*roomCloud(0.1 * i, true));  // the map rolls every 20 clouds
  EXPECT_GT(map.occupiedIn(kPersonRegion).occupied, 0u);
  EXPECT_EQ(map.occupiedIn(boxAt({3.5, 0.0, 1.0}, {0.2, 2.0, 1.0})).occupied, 0u);
}

TEST(OccupancyMap, NoDepthCastsNothingAndAMalformedCloudIsIgnored) {
  OccupancyMap map;
  auto cloud = roomCloud(0.0, true);
  for (auto& p : cloud->organized.points) p = Eigen::Vector3f::Constant(std::nanf(""));
  map.insert(*cloud);
  EXPECT_EQ(map.occupiedCount(), 0u);
  auto malformed = roomCloud(0.0, true);
  malformed->organized.points.pop_back();  // fewer points than width x height
  map.insert(*malformed);
  EXPECT_EQ(map.occupiedCount(), 0u);
  EXPECT_EQ(map.occupiedIn(kPersonRegion).stamp, 0.0);
}
