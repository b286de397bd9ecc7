// DoorFrame through the real scene, on the depth points of a door in its frame as a camera 1.5 m
// in front sees them (a 1 cm grid, stereo noise along each ray): the latch post found by the swept
// capsule, the doorway frame on the door's plane, the open angle, and push or pull from the swing's
// side when open and from the recess when closed, for both hinge sides; the Door's frames come
// through the frame lookup as they would from tf2.
#include <cmath>
#include <regex>

#include <gtest/gtest.h>

#include "scene_objects_plugins/scene.h"
#include "synthetic_door_frame.h"

using namespace scene_objects_plugins;

using scene_test::Door;
using scene_test::doorCloud;

namespace {
struct Fixture {
  Scene scene{builtinObjectTypes()};
  explicit Fixture(const Door& d, bool with_door = true) {
    if (with_door) scene.setFrameLookup(scene_test::doorFrames(d));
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
