// ApproachTable through the real scene: a table's top and front face as a camera 1.6 m up sees
// them (points on a 1 cm grid, stereo noise along each ray), the soles from the frame lookup; the
// frame lands on the near edge, squared to it, at the feet's height, whatever the table's height
// and yaw; no cloud, no table and a missing foot give reasons.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "scene_objects_plugins/scene.h"

using namespace scene_objects_plugins;

namespace {
const Eigen::Vector3d kCamera(0.05, 0.0, 1.6);

struct Table {
  double edge_x = 0.6;   // near edge's distance ahead of the origin, at y = 0
  double yaw_deg = 0.0;  // of the edge
  double height = 0.75;
  double thickness = 0.04;
  double width = 1.2;  // along the edge
  double depth = 0.7;
};

// Points of the table's top and front face in world, each pushed along its camera ray by noise of
// sigma * distance^2 (stereo's growth with depth).
std::shared_ptr<ImageCloud> tableCloud(const Table& t, double sigma_at_1m, unsigned seed = 1) {
  auto cloud = std::make_shared<ImageCloud>();
  cloud->stamp = 1.0;
  cloud->viewpoint = kCamera;
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Rotation2Dd turn(t.yaw_deg * M_PI / 180.0);
  auto add = [&](double along, double across, double z) {
    const Eigen::Vector2d xy = turn * Eigen::Vector2d(t.edge_x + across, along);
    Eigen::Vector3d p(xy.x(), xy.y(), z);
    const Eigen::Vector3d ray = p - kCamera;
    p += ray.normalized() * noise(random) * sigma_at_1m * ray.squaredNorm();
    cloud->points.push_back(p.cast<float>());
  };
  for (double along = -t.width / 2; along <= t.width / 2; along += 0.01) {
    for (double across = 0.0; across <= t.depth; across += 0.01) add(along, across, t.height);
    for (double z = t.height - t.thickness; z < t.height; z += 0.01) add(along, 0.0, z);
  }
  return cloud;
}

struct Fixture {
  Scene scene{builtinObjectTypes()};
  explicit Fixture(const Eigen::Vector3d& feet = Eigen::Vector3d::Zero(), bool with_feet = true) {
    scene.setFrameLookup([feet, with_feet](const std::string& frame, Eigen::Isometry3d& pose) -> std::string {
      if (!with_feet) return "tf2: no " + frame;
      pose = Eigen::Isometry3d::Identity();
      if (frame == "left_sole_frame")
        pose.translation() = feet + Eigen::Vector3d(0, 0.1, 0);
      else if (frame == "right_sole_frame")
        pose.translation() = feet + Eigen::Vector3d(0, -0.1, 0);
      else
        return "tf2: no " + frame;
      return "";
    });
  }
  std::string setup(const std::string& fields = R"({"minPoints": 40})") {
    return scene.setupObject("ApproachTable", "table", fields, 1.0);
  }
  Scene::Frame frame(const std::string& part = "") {
    for (const auto& f : scene.frames())
      if (f.object == "table" && f.part == part) return f;
    ADD_FAILURE() << "no frame table/" << part;
    return {};
  }
};

double yawDeg(const Eigen::Isometry3d& pose) {
  return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) * 180.0 / M_PI;
}

// Distance of a point ahead of the table's edge line (negative: on the robot's side).
double aheadOfEdge(const Table& t, const Eigen::Vector3d& p) {
  const double yaw = t.yaw_deg * M_PI / 180.0;
  return std::cos(yaw) * p.x() + std::sin(yaw) * p.y() - t.edge_x;
}
}  // namespace

TEST(ApproachTable, FrameOnTheNearEdgeAtTheFeetSquaredToIt) {
  for (const Table table : {Table{}, Table{0.9, 8.0, 0.7}, Table{0.5, -10.0, 0.85}}) {
    Fixture f;
    f.scene.setCloud(tableCloud(table, 0.0));
    ASSERT_EQ(f.setup(), "");
    const auto frame = f.frame();
    EXPECT_NEAR(aheadOfEdge(table, frame.pose_in_world.translation()), 0.0, 0.012) << table.edge_x;
    EXPECT_NEAR(yawDeg(frame.pose_in_world), table.yaw_deg, 1.5);
    EXPECT_NEAR(frame.pose_in_world.translation().z(), 0.0, 1e-9);  // the feet's height
    EXPECT_NEAR(frame.pose_in_world.translation().y(), 0.0, 0.1);   // between the capsules
    EXPECT_DOUBLE_EQ(frame.stamp, 1.0);
    const auto left = f.frame("left_edge");
    EXPECT_NEAR(left.pose_in_world.translation().z(), table.height, 0.02);
    EXPECT_NEAR(aheadOfEdge(table, left.pose_in_world.translation()), 0.0, 0.012);
  }
}

TEST(ApproachTable, StereoNoiseAlongTheRaysIsTakenOut) {
  const Table table{0.8, 5.0};
  Fixture f;
  f.scene.setCloud(tableCloud(table, 0.02));  // 2 cm at 1 m, about 3.5 cm at the edge
  ASSERT_EQ(f.setup(), "");
  EXPECT_NEAR(aheadOfEdge(table, f.frame().pose_in_world.translation()), 0.0, 0.02);
  EXPECT_NEAR(yawDeg(f.frame().pose_in_world), table.yaw_deg, 2.0);
}

TEST(ApproachTable, TheFrameFollowsTheFeet) {
  const Table table{1.2, 0.0};
  Fixture f(Eigen::Vector3d(0.3, 0.2, 0.05));
  f.scene.setCloud(tableCloud(table, 0.0));
  ASSERT_EQ(f.setup(), "");
  const auto frame = f.frame();
  EXPECT_NEAR(frame.pose_in_world.translation().y(), 0.2, 1e-6);
  EXPECT_NEAR(frame.pose_in_world.translation().z(), 0.05, 1e-9);
  EXPECT_NEAR(aheadOfEdge(table, frame.pose_in_world.translation()), 0.0, 0.012);
}

TEST(ApproachTable, ReasonsWhenItCannotFindTheEdge) {
  {
    Fixture f;
    EXPECT_EQ(f.setup(), "cannot set up ApproachTable 'table': no point cloud yet");
  }
  {
    Fixture f;
    f.scene.setCloud(tableCloud(Table{3.0}, 0.0));  // beyond the range
    EXPECT_EQ(f.setup(),
              "cannot set up ApproachTable 'table': no table edge within 2.50 m ahead: the left capsule "
              "held 0 points at most (minPoints 40)");
  }
  {
    Fixture f(Eigen::Vector3d::Zero(), false);
    f.scene.setCloud(tableCloud(Table{}, 0.0));
    EXPECT_EQ(f.setup(),
              "cannot set up ApproachTable 'table': leftFoot: no scene object 'left_sole_frame', and "
              "tf2: no left_sole_frame");
  }
  {
    Fixture f;
    f.scene.setCloud(tableCloud(Table{}, 0.0));
    EXPECT_EQ(f.setup(R"({"bottom": 1.0, "top": 0.5})"),
              "cannot set up ApproachTable 'table': top (0.500 m) must be above bottom (1.000 m)");
  }
}
