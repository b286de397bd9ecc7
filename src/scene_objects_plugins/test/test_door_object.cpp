// Door through the real scene: a panel's approach face and a lever (spindle rose and a handle
// pointing back toward the hinge) as depth points with noise, fed as detections with their mask
// points; the mechanism frame lands on the spindle on the face, x toward the camera, z up; the
// hinge part at the panel's hinge edge; hinge side from the panel's side of the lever, mirrored
// doors mirrored; missing detections and bad panels give reasons.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "scene_objects_plugins/door_object.h"
#include "scene_objects_plugins/scene.h"
#include "scene_test_support.h"

using namespace scene_objects_plugins;

namespace {
// A door in world, its lever as bullet_sim builds it (a 3 cm rose on the face, a spindle, a
// 13 cm handle 5.5 cm out pointing to the hinge; the handle hides the rose behind it): approach face at x = face_x
// facing -x (the camera at the origin looks along +x), yawed by yaw about the spindle; hinge on the camera's right
// (world -y) when right_hinge.
struct Door {
  double face_x = 1.3;
  double spindle_y = 0.3;  // world y of the spindle
  double yaw_deg = 0.0;
  bool right_hinge = true;
  double width = 0.91;
  double lever_height = 1.0;
};

struct DoorPoints {
  MaskPointsInWorld panel, lever;
  Eigen::Vector3d spindle;
  Eigen::Vector3d hinge_edge;
};

DoorPoints doorPoints(const Door& d, double noise_m, unsigned seed = 3) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  const double toward_hinge = d.right_hinge ? -1.0 : 1.0;  // world y from the spindle to the hinge
  const Eigen::AngleAxisd turn(d.yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d spindle(d.face_x, d.spindle_y, d.lever_height);
  // offset: (out of the face toward the camera, toward the hinge, up) from the spindle
  // Returns a vector, not an Eigen expression: one would refer to p and ray after they are gone.
  auto at = [&](double out, double along, double up) -> Eigen::Vector3f {
    Eigen::Vector3d p = spindle + turn * Eigen::Vector3d(-out, toward_hinge * along, up);
    const Eigen::Vector3d ray = p.normalized();  // from the camera at the origin
    return (p + ray * noise(random)).cast<float>();
  };
  auto panel = std::make_shared<std::vector<Eigen::Vector3f>>();
  auto lever = std::make_shared<std::vector<Eigen::Vector3f>>();
  for (double along = -0.075; along <= d.width - 0.075; along += 0.01)
    for (double up = -d.lever_height; up <= 2.0 - d.lever_height; up += 0.01)
      if (std::abs(along - 0.05) > 0.07 || std::abs(up) > 0.03) panel->push_back(at(0.0, along, up));
  for (double along = -0.011; along <= 0.13 - 0.011; along += 0.004)  // the handle, 5.5 cm out
    for (double up = -0.011; up <= 0.011; up += 0.004) lever->push_back(at(0.055, along, up));
  for (double out = 0.0; out <= 0.055; out += 0.005) lever->push_back(at(out, 0.0, 0.0));  // spindle
  for (double along = -0.03; along <= 0.03; along += 0.004)  // the rose, 3 cm in radius, on the face
    for (double up = -0.03; up <= 0.03; up += 0.004)
      if (along * along + up * up <= 0.03 * 0.03 && (std::abs(up) > 0.011 || along < -0.011))
        lever->push_back(at(0.006, along, up));
  return {panel, lever, spindle, spindle + turn * Eigen::Vector3d(0, toward_hinge * (d.width - 0.075), 0)};
}

struct Fixture {
  Scene scene{builtinObjectTypes()};
  DoorPoints door;
  explicit Fixture(const Door& d, double noise = 0.0) : door(doorPoints(d, noise)) {}
  void feed(double from, double to, bool with_panel = true) {
    auto centroid = [](const MaskPointsInWorld& points) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const auto& p : *points) sum += p.cast<double>();
      return Eigen::Vector3d(sum / double(points->size()));
    };
    Eigen::Isometry3d camera = scene_test::cameraLookingAlongX();
    camera.translation() = Eigen::Vector3d::Zero();
    for (double t = from; t <= to + 1e-9; t += 0.1) {
      std::vector<RawDetection> batch{{"door_lever", 0.9, centroid(door.lever), door.lever}};
      if (with_panel) batch.push_back({"door_panel", 0.9, centroid(door.panel), door.panel});
      scene.addDetections(t, batch, camera, t);
    }
  }
  Scene::Frame frame(const std::string& part = "") {
    for (const auto& f : scene.frames())
      if (f.object == "door" && f.part == part) return f;
    ADD_FAILURE() << "no frame door/" << part;
    return {};
  }
};

double yawDeg(const Eigen::Isometry3d& pose) {
  return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) * 180.0 / M_PI;
}
}  // namespace

TEST(DoorObject, MechanismFrameOnTheSpindleFacingTheCamera) {
  for (const Door door : {Door{}, Door{1.5, 0.2, 10.0}, Door{1.2, -0.3, -8.0, false}}) {
    Fixture f(door, 0.005);
    f.feed(0.0, 1.5);
    ASSERT_EQ(f.scene.setupObject("Door", "door", "{}", 1.5), "");
    const auto mechanism = f.frame();
    EXPECT_LT((mechanism.pose_in_world.translation() - f.door.spindle).norm(), 0.015) << door.yaw_deg;
    EXPECT_NEAR(std::remainder(yawDeg(mechanism.pose_in_world) - (180.0 + door.yaw_deg), 360.0), 0.0, 1.0);
    EXPECT_NEAR(mechanism.pose_in_world.linear()(2, 2), 1.0, 1e-9);  // z up
    const auto hinge = f.frame("hinge");
    EXPECT_LT((hinge.pose_in_world.translation() - f.door.hinge_edge).norm(), 0.03);
  }
}

TEST(DoorObject, HingeSideFromThePanelsSideOfTheMechanism) {
  for (bool right : {true, false}) {
    Fixture f(Door{1.3, 0.0, 0.0, right});
    f.feed(0.0, 1.5);
    ASSERT_EQ(f.scene.setupObject("Door", "door", "{}", 1.5), "");
    // The hinge part's y in the mechanism frame: + on the camera's right.
    const auto mechanism = f.frame(), hinge = f.frame("hinge");
    const double y = (mechanism.pose_in_world.inverse() * hinge.pose_in_world.translation()).y();
    EXPECT_EQ(y > 0, right);
    EXPECT_NEAR(std::abs(y), 0.91 - 0.075, 0.02);
  }
}

TEST(DoorObject, CentroidMechanismPointSitsOnTheHandle) {
  Fixture f(Door{});
  f.feed(0.0, 1.5);
  ASSERT_EQ(f.scene.setupObject("Door", "door", R"({"mechanismPoint": "centroid"})", 1.5), "");
  // The handle points 13 cm back toward the hinge: its points' median is off the spindle.
  EXPECT_GT((f.frame().pose_in_world.translation() - f.door.spindle).norm(), 0.015);
}

TEST(DoorObject, ReasonsWhenItCannotBeSetUp) {
  {
    Fixture f(Door{});
    f.feed(0.0, 1.5, false);
    EXPECT_EQ(f.scene.setupObject("Door", "door", "{}", 1.5),
              "cannot set up Door 'door': no stable door_panel detection");
  }
  {
    Fixture f(Door{});
    EXPECT_EQ(f.scene.setupObject("Door", "door", "{}", 1.5),
              "cannot set up Door 'door': no stable door_lever detection");
  }
  {
    Fixture f(Door{});
    f.feed(0.0, 1.5);
    EXPECT_EQ(f.scene.setupObject("Door", "door", R"({"minPanelPoints": 100000})", 1.5),
              "cannot set up Door 'door': door_panel: only " + std::to_string(f.door.panel->size()) +
                  " points for a plane (at least 100000)");
  }
}

TEST(DoorObject, FollowsThePanelAndReportsItsDetectionsLoss) {
  Fixture f(Door{});
  f.feed(0.0, 1.5);
  ASSERT_EQ(f.scene.setupObject("Door", "door", "{}", 1.5), "");
  std::string reason;
  EXPECT_TRUE(f.scene.objectReady("door", 1.6, reason)) << reason;
  f.scene.refresh(10.0);  // nothing seen since 1.5 s
  EXPECT_FALSE(f.scene.objectReady("door", 10.0, reason));
  EXPECT_NE(reason.find("is lost"), std::string::npos) << reason;
}

// A live door swinging open about its hinge, 3 deg per look: once it has turned 5 deg the hinge fit
// places part hinge_axis on the true axis and part leaf at the open angle; a door that has not
// moved (or has turned less than 5 deg) has neither.
TEST(DoorObject, TheHingeAxisAndOpenAngleComeFromTheSwing) {
  const Door closed{};  // hinge on the camera's right: the axis at the panel's far edge, on the face
  const Eigen::Vector2d axis(closed.face_x, closed.spindle_y - (closed.width - 0.075));
  auto swung = [&](double open_deg) {  // the door turned about the axis, latch edge toward the camera
    const Eigen::Rotation2Dd turn(open_deg * M_PI / 180.0);
    const Eigen::Vector2d spindle = axis + turn * (Eigen::Vector2d(closed.face_x, closed.spindle_y) - axis);
    return Door{spindle.x(), spindle.y(), open_deg};
  };
  Fixture f(closed, 0.004);
  f.feed(0.0, 1.5);
  ASSERT_EQ(f.scene.setupObject("Door", "door", "{}", 1.5), "");
  auto has = [&](const std::string& part) {
    for (const auto& frame : f.scene.frames())
      if (frame.object == "door" && frame.part == part) return true;
    return false;
  };
  EXPECT_FALSE(has("hinge_axis"));  // closed: where it turns is not known yet
  double t = 1.5;
  for (double open = 3.0; open <= 30.0 + 1e-9; open += 3.0) {
    f.door = doorPoints(swung(open), 0.004, static_cast<unsigned>(open));
    f.feed(t + 0.1, t + 0.3);
    t += 0.3;
    f.scene.refresh(t);
    if (open < 5.0) EXPECT_FALSE(has("hinge_axis")) << open << " deg";
  }
  ASSERT_TRUE(has("hinge_axis"));
  const auto hinge_axis = f.frame("hinge_axis"), leaf = f.frame("leaf");
  EXPECT_LT((hinge_axis.pose_in_world.translation().head<2>() - axis).norm(), 0.02);
  EXPECT_NEAR(hinge_axis.pose_in_world.translation().z(), closed.lever_height, 0.03);      // at the mechanism's height
  EXPECT_NEAR(std::remainder(yawDeg(hinge_axis.pose_in_world) - 180.0, 360.0), 0.0, 2.0);  // x: the closed face's
  EXPECT_NEAR(std::remainder(yawDeg(leaf.pose_in_world) - yawDeg(hinge_axis.pose_in_world), 360.0), 30.0, 2.0);
}
