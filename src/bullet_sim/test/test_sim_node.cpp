// The sim node under a real roscore (rostest): topics, tf, services, camera and detections.
#include <behavior_msgs/DetectionArray.h>
#include <behavior_msgs/SimAddObject.h>
#include <behavior_msgs/SimApplyImpulse.h>
#include <behavior_msgs/SimApplyWrench.h>
#include <behavior_msgs/SimObjectStateArray.h>
#include <behavior_msgs/SimRemoveObject.h>
#include <behavior_msgs/SimReset.h>
#include <behavior_msgs/SimSetObjectPose.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>

#include <functional>
#include <mutex>

#include "ros_wait.h"

namespace {
// The latest message on a topic, safe to read from the test thread.
template <typename Msg>
class Latest {
 public:
  explicit Latest(const std::string& topic) {
    ros::NodeHandle nh;
    sub_ = nh.subscribe<Msg>(topic, 5, [this](const boost::shared_ptr<const Msg>& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      msg_ = m;
    });
  }
  bool connected() const { return sub_.getNumPublishers() > 0; }
  boost::shared_ptr<const Msg> get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return msg_;
  }

 private:
  mutable std::mutex mutex_;
  boost::shared_ptr<const Msg> msg_;
  ros::Subscriber sub_;
};

using bullet_sim::test::waitFor;

// Waits for `seconds` of simulated time.
bool waitSim(double seconds) {
  const ros::Time end = ros::Time::now() + ros::Duration(seconds);
  return waitFor([&] { return ros::Time::now() >= end; }, 60.0);
}

Latest<behavior_msgs::SimObjectStateArray>& truth() {
  static Latest<behavior_msgs::SimObjectStateArray> latest("/sim/ground_truth/objects");
  return latest;
}

// Ground truth of one object, once it is published after `after` (sim time).
bool objectState(const std::string& name, behavior_msgs::SimObjectState& out, const ros::Time& after = ros::Time(0)) {
  const auto msg = truth().get();
  if (!msg || msg->header.stamp < after) return false;
  for (const auto& o : msg->objects)
    if (o.name == name) {
      out = o;
      return true;
    }
  return false;
}

double hinge() {
  behavior_msgs::SimObjectState s;
  return objectState("door", s) ? s.joint_position.at(0) : -1.0;
}

template <typename Srv>
bool call(const std::string& name, Srv& srv) {
  if (!ros::service::waitForService(name, ros::Duration(20.0))) return false;
  return ros::service::call(name, srv);
}

bool wrench(const std::string& body, double fx, double tx, bool at_com, double duration) {
  behavior_msgs::SimApplyWrench srv;
  srv.request.body = body;
  srv.request.wrench.force.x = fx;
  srv.request.wrench.torque.x = tx;
  srv.request.point.x = -0.05;  // near the latch edge of the right pull door, 1 m up
  srv.request.point.y = 0.3;
  srv.request.point.z = 1.0;
  srv.request.at_center_of_mass = at_com;
  srv.request.duration = duration;
  return call("/sim/apply_wrench", srv) && srv.response.success;
}
}  // namespace

TEST(SimNode, PublishesClockAndJointStates) {
  Latest<sensor_msgs::JointState> joints("/joint_states");
  Latest<rosgraph_msgs::Clock> clock("/clock");
  ASSERT_TRUE(waitFor([&] { return joints.get() && clock.get() && clock.get()->clock.toSec() > 0.2; }));
  const auto js = joints.get();
  EXPECT_EQ(js->name.size(), 43u);
  EXPECT_EQ(js->position.size(), js->name.size());
  EXPECT_EQ(js->effort.size(), js->name.size());
  const double t0 = clock.get()->clock.toSec();
  ASSERT_TRUE(waitFor([&] { return clock.get()->clock.toSec() > t0 + 0.5; }));
}

TEST(SimNode, RobotStandsUnderJointHoldAndTfReachesTheCamera) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  std::string error;
  ASSERT_TRUE(waitFor([&] {
    return buffer.canTransform("world", "head_camera_left_optical_frame", ros::Time(0), &error);
  })) << error;
  ASSERT_TRUE(waitSim(2.0));
  behavior_msgs::SimObjectState robot;
  ASSERT_TRUE(waitFor([&] { return objectState("robot", robot); }));
  EXPECT_GT(robot.pose.position.z, 0.9);  // pelvis about 1.0 m up: standing, not fallen
  const auto camera = buffer.lookupTransform("world", "head_camera_left_optical_frame", ros::Time(0));
  EXPECT_NEAR(camera.transform.translation.z, 1.57, 0.08);

  Latest<geometry_msgs::WrenchStamped> support("/sim/pelvis_support/wrench");
  ASSERT_TRUE(waitFor([&] { return support.get() != nullptr; }));
  EXPECT_EQ(support.get()->wrench.force.z, 0.0);  // ~pelvis_support none: no help
}

TEST(SimNode, LatchedDoorOpensOnlyPastTheReleaseAngleAndTheCloserShutsIt) {
  ASSERT_TRUE(waitFor([] { return hinge() >= -0.5; }));
  ASSERT_TRUE(wrench("door/panel", -60.0, 0.0, false, 1.0));
  ASSERT_TRUE(waitSim(1.0));
  EXPECT_LT(hinge(), 0.01);

  ASSERT_TRUE(wrench("door/lever", 0.0, 3.0, true, 2.0));
  ASSERT_TRUE(waitSim(0.3));
  ASSERT_TRUE(wrench("door/panel", -60.0, 0.0, false, 1.2));
  EXPECT_TRUE(waitFor([] { return hinge() > 0.4; }));
  EXPECT_TRUE(waitFor(
      [] {
        behavior_msgs::SimObjectState s;
        return objectState("door", s) && s.latched && s.joint_position.at(0) < 0.02;
      },
      40.0));
}

TEST(SimNode, ObjectServicesAddMoveDisturbAndRemove) {
  behavior_msgs::SimAddObject add;
  add.request.description = "{name: test_ball, type: ball, color: blue, pose: {x: -0.5, y: 1.0, z: 0.3}}";
  ASSERT_TRUE(call("/sim/add_object", add));
  ASSERT_TRUE(add.response.success) << add.response.message;
  behavior_msgs::SimObjectState ball;
  EXPECT_TRUE(waitFor([&] { return objectState("test_ball", ball) && ball.pose.position.z < 0.04; }));

  behavior_msgs::SimSetObjectPose set;
  set.request.name = "test_ball";
  set.request.pose.position.x = -0.5;
  set.request.pose.position.y = 1.5;
  set.request.pose.position.z = 0.033;
  set.request.pose.orientation.w = 1.0;
  ASSERT_TRUE(call("/sim/set_object_pose", set));
  ASSERT_TRUE(set.response.success) << set.response.message;
  EXPECT_TRUE(waitFor([&] { return objectState("test_ball", ball) && std::abs(ball.pose.position.y - 1.5) < 0.01; }));

  behavior_msgs::SimApplyImpulse impulse;
  impulse.request.body = "test_ball";
  impulse.request.linear.x = 0.03;  // ~0.5 m/s
  impulse.request.at_center_of_mass = true;
  ASSERT_TRUE(call("/sim/apply_impulse", impulse));
  ASSERT_TRUE(impulse.response.success) << impulse.response.message;
  EXPECT_TRUE(waitFor([&] { return objectState("test_ball", ball) && ball.pose.position.x > -0.3; }));

  behavior_msgs::SimRemoveObject remove;
  remove.request.name = "test_ball";
  ASSERT_TRUE(call("/sim/remove_object", remove));
  EXPECT_TRUE(remove.response.success);
  const ros::Time after = ros::Time::now();
  EXPECT_TRUE(waitFor([&] {
    const auto msg = truth().get();
    return msg && msg->header.stamp > after && !objectState("test_ball", ball);
  }));
  ASSERT_TRUE(call("/sim/remove_object", remove));
  EXPECT_FALSE(remove.response.success);
  EXPECT_FALSE(remove.response.message.empty());
}

TEST(SimNode, HeadCameraPublishesCloudInfoAndDetections) {
  Latest<sensor_msgs::PointCloud2> cloud("/head_camera/points");
  Latest<sensor_msgs::CameraInfo> info("/head_camera/color/camera_info");
  Latest<behavior_msgs::DetectionArray> detections("/head_camera/detections");
  ASSERT_TRUE(waitFor([&] { return cloud.get() && info.get() && detections.get(); }));
  EXPECT_EQ(cloud.get()->width, 320u);
  EXPECT_EQ(cloud.get()->height, 180u);
  EXPECT_EQ(cloud.get()->header.frame_id, "head_camera_left_optical_frame");
  EXPECT_EQ(cloud.get()->fields.size(), 4u);
  EXPECT_NEAR(info.get()->K[0], 160.0 / std::tan(55.0 * M_PI / 180.0), 1e-6);
  // The robot faces the door from 1.3 m: panel and lever are in view.
  bool panel = false, lever = false;
  ASSERT_TRUE(waitFor([&] {
    for (const auto& d : detections.get()->detections) {
      panel |= d.class_name == "door_panel";
      lever |= d.class_name == "door_lever";
    }
    return panel && lever;
  }));
  const auto d = detections.get();
  EXPECT_LE(d->header.stamp, ros::Time::now());
  for (const auto& det : d->detections) EXPECT_EQ(det.mask.data.size(), det.box.width * det.box.height);
}

TEST(SimNode, FullResolutionFrameOnDemand) {
  Latest<sensor_msgs::PointCloud2> cloud("/head_camera/full_res/points");
  ASSERT_TRUE(waitFor([&] { return cloud.connected(); }));  // the frame is one-shot: connect first
  std_srvs::Trigger trigger;
  ASSERT_TRUE(call("/head_camera/capture_full_resolution", trigger));
  EXPECT_TRUE(trigger.response.success) << trigger.response.message;
  ASSERT_TRUE(waitFor([&] { return cloud.get() != nullptr; }));
  EXPECT_EQ(cloud.get()->width, 1280u);
  EXPECT_EQ(cloud.get()->height, 720u);
}

TEST(SimNode, ResetRebuildsTheWorldAndClockStaysMonotonic) {
  behavior_msgs::SimAddObject add;
  add.request.description = "{name: extra, type: box, pose: {x: 0.5, y: 2.0, z: 0.2}}";
  ASSERT_TRUE(call("/sim/add_object", add));
  behavior_msgs::SimObjectState s;
  ASSERT_TRUE(waitFor([&] { return objectState("extra", s); }));
  const ros::Time before = ros::Time::now();
  behavior_msgs::SimReset reset;
  ASSERT_TRUE(call("/sim/reset", reset));
  ASSERT_TRUE(reset.response.success) << reset.response.message;
  EXPECT_TRUE(waitFor([&] {
    const auto msg = truth().get();
    return msg && msg->header.stamp > before && !objectState("extra", s) && objectState("door", s);
  }));
  EXPECT_GE(ros::Time::now(), before);
  // The servos kept the hold command through the reset: the rebuilt robot stands.
  ASSERT_TRUE(waitSim(1.5));
  behavior_msgs::SimObjectState robot;
  ASSERT_TRUE(objectState("robot", robot));
  EXPECT_GT(robot.pose.position.z, 0.9);
}
