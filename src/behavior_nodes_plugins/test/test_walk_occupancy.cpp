// A walk against the scene's occupancy: a plan whose swing volume holds occupied voxels is refused
// before anything is sent, with the step and where; a clear plan is sent and says its swings are
// clear; without a map (or with avoidOccupied off) the plan goes unchecked, as before maps. The
// scene here is a test double that holds one occupied point.
#include "tree_runner.h"

#include <behavior_core/behavior_scene.h>

#include "behavior_nodes_plugins/pose_math.h"
#include "behavior_nodes_plugins/walking_limits.h"
#include "fake_robot_link.h"

using namespace behavior_nodes_plugins::test_support;
using behavior_nodes_plugins::poseFromXyzRpyDeg;

namespace {

// One occupied voxel at `point` (world); box queries in world only, as the walk makes them.
class OnePointScene : public behavior_core::EmptyScene {
 public:
  std::optional<Eigen::Vector3d> point;
  std::string error;  // when set, the scene cannot tell
  mutable int queries = 0;
  std::string countOccupiedInShape(const behavior_core::ShapeQuery& q, double,
                                   behavior_core::OccupancyQueryResult& result) const override {
    ++queries;
    if (!error.empty()) return error;
    result = {};
    if (q.shape != "box" || q.frame != "world" || !point) return "";
    const Eigen::Isometry3d box = poseFromXyzRpyDeg(q.x, q.y, q.z, q.roll_deg, q.pitch_deg, q.yaw_deg);
    const Eigen::Vector3d local = box.inverse() * *point;
    if (std::abs(local.x()) <= q.size_x / 2 && std::abs(local.y()) <= q.size_y / 2 &&
        std::abs(local.z()) <= q.size_z / 2) {
      result.occupied = 1;
      result.first_x = point->x(), result.first_y = point->y(), result.first_z = point->z();
    }
    return "";
  }
};

bool logged(NodeState& node, const std::string& text) {
  for (const auto& entry : node.log.entries())
    if (entry.text.find(text) != std::string::npos) return true;
  return false;
}

class WalkOccupancy : public ::testing::Test {
 protected:
  WalkOccupancy() {
    link.limits = behavior_nodes_plugins::dryRunWalkingLimits();
    link.frames["world"] = Eigen::Isometry3d::Identity();
    link.frames["left_sole_frame"] = poseFromXyzRpyDeg(0.0, 0.1, 0.0, 0, 0, 0);
    link.frames["right_sole_frame"] = poseFromXyzRpyDeg(0.0, -0.1, 0.0, 0, 0, 0);
  }
  // Two meters ahead, in the dry run's 0.2 m strides.
  static std::string walk(bool avoid = true) {
    return control("Sequence", "Root",
                   {std::string(R"({"type": "WalkAction", "name": "Ahead", "parentFrame": "world", "mode": "goal",
                                 "x": 2.0, "y": 0.0, "yawDeg": 0, "avoidOccupied": )") +
                    (avoid ? "true" : "false") + "}"});
  }
  // Runs one tick of the walk, automatic execution on.
  void tickOnce(TreeRunner& runner) {
    runner.controls().automaticExecution = true;
    runner.tick();
  }
  FakeRobotLink link;
  OnePointScene scene;
  behavior_core::MirrorTable table;
  RecordingLogSink log;
  RobotContext context{link, scene, table, log};
};

}  // namespace

TEST_F(WalkOccupancy, ASwingThroughAnOccupiedVoxelIsRefusedBeforeAnythingMoves) {
  scene.point = Eigen::Vector3d(1.0, 0.1, 0.2);  // a person's foot in the left foot's path, 1 m ahead
  TreeRunner runner(walk(), &context);
  tickOnce(runner);
  EXPECT_TRUE(link.plans.empty());
  EXPECT_TRUE(runner.leaf("Ahead").leaf.hasFailed);
  EXPECT_TRUE(
      logged(runner.leaf("Ahead"), "(left foot) would swing through 1 occupied voxels, one at (1.00, 0.10, 0.20)"));
}

TEST_F(WalkOccupancy, ClearSwingsAreSentAndSaySo) {
  scene.point = Eigen::Vector3d(1.0, 0.6, 0.2);  // beside the path
  TreeRunner runner(walk(), &context);
  tickOnce(runner);
  ASSERT_EQ(link.plans.size(), 1u);
  EXPECT_GE(scene.queries, int(link.plans[0].footsteps.size()));  // every step's swing was asked about
  EXPECT_TRUE(logged(runner.leaf("Ahead"), "swings clear"));
}

TEST_F(WalkOccupancy, TheFloorAndTheRobotsOwnShanksDoNotBlock) {
  for (const Eigen::Vector3d& point : {Eigen::Vector3d(1.0, 0.1, 0.03),     // the floor's voxels
                                       Eigen::Vector3d(0.0, 0.1, 0.2),      // the left shank, at lift-off
                                       Eigen::Vector3d(0.0, -0.1, 0.2)}) {  // the right one
    scene.point = point;
    link.plans.clear();
    TreeRunner runner(walk(), &context);
    tickOnce(runner);
    EXPECT_EQ(link.plans.size(), 1u) << point.transpose();
  }
}

TEST_F(WalkOccupancy, WithoutAMapOrWithAvoidOccupiedOffThePlanGoesUnchecked) {
  scene.error = "cannot check occupancy: the scene keeps no occupancy map";
  TreeRunner unchecked(walk(), &context);
  tickOnce(unchecked);
  ASSERT_EQ(link.plans.size(), 1u);
  EXPECT_TRUE(logged(unchecked.leaf("Ahead"), "swings unchecked: cannot check occupancy"));

  scene.error.clear();
  scene.point = Eigen::Vector3d(1.0, 0.1, 0.2);
  scene.queries = 0;
  TreeRunner off(walk(false), &context);
  tickOnce(off);
  EXPECT_EQ(link.plans.size(), 2u);
  EXPECT_EQ(scene.queries, 0);
}
