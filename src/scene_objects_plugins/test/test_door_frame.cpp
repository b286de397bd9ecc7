// DoorFrame through the real scene, on the depth points of a door in its frame as a camera 1.5 m
// in front sees them (a 1 cm grid, stereo noise along each ray): the latch post found by the swept
// capsule, the doorway frame on the door's plane, the open angle, and push or pull from the swing's
// side when open and from the recess when closed, for both hinge sides; the Door's frames come
// through the frame lookup as they would from tf2.
#include <cmath>
#include <random>
#include <regex>

#include <gtest/gtest.h>

#include "scene_objects_plugins/scene.h"

using namespace scene_objects_plugins;

namespace {
const Eigen::Vector3d kCamera(-1.5, 0.1, 1.5);

// The simulator's door (bullet_sim door.h) in the door's frame: the doorway's middle on the floor,
// +x through it away from the camera. A pull panel is flush with the near face of the posts, a
// push panel with the far face (inset: the posts stand in front of it).
struct Door {
  bool push = false;
  bool hinge_right = true;  // as the camera sees it: -y
  double open_deg = 0.0;    // toward the camera when pull, away when push
  double width = 0.91, thickness = 0.045, frame_depth = 0.14, post_width = 0.08, gap = 0.004;
  double mechanism_height = 1.0, mechanism_inset = 0.075;
  bool with_posts = true;

  double side() const { return hinge_right ? -1.0 : 1.0; }  // the hinge's y sign
  Eigen::Vector2d hingeAxis() const { return {push ? frame_depth / 2 : -frame_depth / 2, side() * width / 2}; }
  // From the hinge toward the latch along the panel, and the face's normal toward the camera.
  Eigen::Vector2d alongPanel() const {
    const double turn = (push ? 1.0 : -1.0) * side() * open_deg * M_PI / 180.0;  // away / toward the camera
    return Eigen::Rotation2Dd(turn) * Eigen::Vector2d(0.0, -side());
  }
  Eigen::Vector2d faceNormal() const {
    const Eigen::Vector2d a = alongPanel();
    Eigen::Vector2d n(-a.y(), a.x());
    return n.x() < 0 ? n : -n;
  }
  // The point of the face toward the camera at s along the panel from its hinge edge.
  Eigen::Vector2d face(double s) const {
    const Eigen::Vector2d near_face_hinge = hingeAxis() + (push ? thickness : 0.0) * faceNormal();
    return near_face_hinge + (gap + s) * alongPanel();
  }
  double panelWidth() const { return width - 2 * gap; }
};

Eigen::Isometry3d onFace(const Door& d, double s) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector2d n = d.faceNormal();
  const Eigen::Vector3d x(n.x(), n.y(), 0.0), z = Eigen::Vector3d::UnitZ();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  const Eigen::Vector2d p = d.face(s);
  pose.translation() = Eigen::Vector3d(p.x(), p.y(), d.mechanism_height);
  return pose;
}

std::shared_ptr<ImageCloud> doorCloud(const Door& d, double sigma_at_1m, unsigned seed = 1) {
  auto cloud = std::make_shared<ImageCloud>();
  cloud->stamp = 2.0;
  cloud->viewpoint = kCamera;
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  auto add = [&](const Eigen::Vector2d& xy, double z) {
    Eigen::Vector3d p(xy.x(), xy.y(), z);
    const Eigen::Vector3d ray = p - kCamera;
    p += ray.normalized() * noise(random) * sigma_at_1m * ray.squaredNorm();
    cloud->points.push_back(p.cast<float>());
  };
  const double near = -d.frame_depth / 2, step = 0.01;
  for (double z = 0.0; z <= 2.0; z += step) {
    for (double s = 0.0; s <= d.panelWidth(); s += step) add(d.face(s), z);
    if (!d.with_posts) continue;
    for (double sign : {-1.0, 1.0}) {
      // The posts' and the wall's near faces.
      for (double y = d.width / 2; y <= d.width / 2 + d.post_width + 0.3; y += step) add({near, sign * y}, z);
      // The jambs, where no closed panel hides them: in front of a push panel's face.
      const double jamb_end = d.open_deg > 0 ? -near : (d.push ? -near - d.thickness : near);
      for (double x = near; x <= jamb_end; x += step) add({x, sign * d.width / 2}, z);
    }
  }
  return cloud;
}

struct Fixture {
  Scene scene{builtinObjectTypes()};
  explicit Fixture(const Door& d, bool with_door = true) {
    const Eigen::Isometry3d mechanism = onFace(d, d.panelWidth() - d.mechanism_inset), hinge = onFace(d, 0.0);
    scene.setFrameLookup([=](const std::string& frame, Eigen::Isometry3d& pose) -> std::string {
      if (with_door && frame == "door")
        pose = mechanism;
      else if (with_door && frame == "door/hinge")
        pose = hinge;
      else
        return "tf2: no " + frame;
      return "";
    });
  }
  std::string setup(const std::string& fields = R"({"door": "door"})") {
    return scene.setupObject("DoorFrame", "door_frame", fields, 2.0);
  }
  Scene::Frame frame(const std::string& part = "") {
    for (const auto& f : scene.frames())
      if (f.object == "door_frame" && f.part == part) return f;
    ADD_FAILURE() << "no frame door_frame/" << part;
    return {};
  }
  std::string summary() {
    for (const auto& status : scene.objectStatuses(2.0))
      if (status.name == "door_frame") return status.summary;
    return "none";
  }
};

double yawDeg(const Eigen::Isometry3d& pose) {
  return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) * 180.0 / M_PI;
}

void expectDoorway(Fixture& f, const Door& d, double yaw_tolerance_deg) {
  const Eigen::Isometry3d doorway = f.frame().pose_in_world;
  // The middle of the doorway (the panel's width from the hinge), through it away from the camera.
  EXPECT_NEAR(yawDeg(doorway), 0.0, yaw_tolerance_deg);
  EXPECT_NEAR(doorway.translation().y(), d.side() * d.width / 2 - d.side() * (d.gap + d.panelWidth() / 2), 0.04);
  // On the posts' near faces (the camera's side of the frame).
  EXPECT_NEAR(doorway.translation().x(), -d.frame_depth / 2, 0.03);
  EXPECT_NEAR(doorway.translation().z(), d.mechanism_height, 1e-6);
  const Eigen::Vector3d post = f.frame("latch_post").pose_in_world.translation();
  EXPECT_NEAR(post.y(), -d.side() * (d.width / 2 + d.post_width / 2), 0.05) << post.transpose();
}
}  // namespace

TEST(DoorFrame, AClosedPullDoorIsFlushWithItsPosts) {
  for (bool right : {true, false}) {
    Door d;
    d.hinge_right = right;
    Fixture f(d);
    f.scene.setCloud(doorCloud(d, 0.005));
    ASSERT_EQ(f.setup(), "");
    expectDoorway(f, d, 1.0);
    EXPECT_EQ(f.summary(), std::string("pull door, hinge on the ") + (right ? "right" : "left") + ", closed (0 deg)")
        << f.summary();
  }
}

TEST(DoorFrame, AClosedPushDoorSitsInsetBetweenItsPosts) {
  for (bool right : {true, false}) {
    Door d;
    d.push = true;
    d.hinge_right = right;
    Fixture f(d);
    f.scene.setCloud(doorCloud(d, 0.005));
    ASSERT_EQ(f.setup(), "");
    expectDoorway(f, d, 1.0);
    EXPECT_EQ(f.summary(), std::string("push door, hinge on the ") + (right ? "right" : "left") + ", closed (0 deg)")
        << f.summary();
  }
}

TEST(DoorFrame, AnOpenDoorIsPushOrPullByTheSideItSwungTo) {
  for (bool push : {false, true})
    for (bool right : {true, false})
      for (double open : {20.0, 45.0}) {
        Door d;
        d.push = push;
        d.hinge_right = right;
        d.open_deg = open;
        Fixture f(d);
        f.scene.setCloud(doorCloud(d, 0.005));
        ASSERT_EQ(f.setup(), "") << "push " << push << " right " << right << " open " << open;
        const std::string summary = f.summary();
        std::smatch found;
        ASSERT_TRUE(std::regex_match(summary, found,
                                     std::regex("(push|pull) door, hinge on the (right|left), open (\\d+) deg")))
            << summary;
        EXPECT_EQ(found[1], push ? "push" : "pull") << summary << ", open " << open;
        EXPECT_EQ(found[2], right ? "right" : "left") << summary;
        EXPECT_NEAR(std::stod(found[3]), open, 4.0) << summary;
        expectDoorway(f, d, 2.0);
      }
}

TEST(DoorFrame, StereoNoiseAsTheHeadCameraHasItDoesNotTurnPullIntoPush) {
  // About 2 cm at 1.5 m, the head camera at 640x360.
  for (bool push : {false, true}) {
    Door d;
    d.push = push;
    Fixture f(d);
    f.scene.setCloud(doorCloud(d, 0.009, 7));
    ASSERT_EQ(f.setup(), "");
    EXPECT_EQ(f.summary().substr(0, 4), push ? "push" : "pull") << f.summary();
  }
}

TEST(DoorFrame, ReasonsWhenTheDoorThePostOrTheCloudIsMissing) {
  Door d;
  {
    Fixture f(d, false);
    f.scene.setCloud(doorCloud(d, 0.0));
    const std::string unnamed = f.setup(R"({})");
    EXPECT_NE(unnamed.find("door"), std::string::npos) << unnamed;
    const std::string error = f.setup();
    EXPECT_NE(error.find("door 'door': "), std::string::npos) << error;
  }
  {
    Fixture f(d);
    EXPECT_NE(f.setup().find("no point cloud yet"), std::string::npos);
  }
  {
    d.with_posts = false;
    Fixture f(d);
    f.scene.setCloud(doorCloud(d, 0.0));
    const std::string error = f.setup();
    EXPECT_NE(error.find("no latch-side post within 90 deg of the panel: the capsule held"), std::string::npos)
        << error;
    EXPECT_NE(error.find("(minPostPoints 150)"), std::string::npos) << error;
  }
}
