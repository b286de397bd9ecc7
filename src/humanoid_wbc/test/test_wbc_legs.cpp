// A leg commanded on the real simulator, standing without the pelvis support: the weight goes
// over the other foot, the left sole rises 5 cm and comes back down, and HOLD gives the foot back
// to balance; and the controller's walking limits on /wbc/walking_limits. Tests run in order on
// one robot.
#include <gtest/gtest.h>

#include <mutex>
#include <utility>

#include <algorithm>

#include <behavior_msgs/WalkingLimits.h>
#include <nodelet/NodeletList.h>

#include "wbc_test_client.h"

namespace humanoid_wbc::test {
namespace {

using behavior_msgs::BodyPartCommand;
using behavior_msgs::CommandStatus;

TEST(WbcLegs, ControllerComesUp) {
  ASSERT_TRUE(client().waitForController(60.0));
  // Legs are refused while the start's weight shift between the feet runs (0.6 s of sim time).
  const ros::Time start = ros::Time::now();
  ASSERT_TRUE(WbcTestClient::waitFor([&] { return (ros::Time::now() - start).toSec() > 1.5; }, 30.0));
}

// robot.launch's default: the simulator and the controller are nodelets of one manager (their
// joint states and commands pass by pointer), under their usual names.
TEST(WbcLegs, SimulatorAndControllerShareOneNodeletManager) {
  ASSERT_TRUE(ros::service::waitForService("robot_manager/list", ros::Duration(30.0)));
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call("robot_manager/list", list));
  const auto& names = list.response.nodelets;
  EXPECT_NE(std::find(names.begin(), names.end(), "/sim"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "/wbc"), names.end());
}

// The controller publishes its own walking limits, latched, from its parameters.
TEST(WbcLegs, PublishesItsWalkingLimitsLatched) {
  behavior_msgs::WalkingLimits limits;
  bool received = false;
  std::mutex mutex;
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe<behavior_msgs::WalkingLimits>(
      "wbc/walking_limits", 1, [&](const behavior_msgs::WalkingLimits::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex);
        limits = *msg;
        received = true;
      });
  ASSERT_TRUE(WbcTestClient::waitFor(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return received;
      },
      10.0))
      << "nothing on /wbc/walking_limits";
  std::lock_guard<std::mutex> lock(mutex);
  const std::pair<const char*, double> expected[] = {
      {"/wbc/walking/max_step_length", limits.max_step_length},
      {"/wbc/walking/planned_step_length", limits.planned_step_length},
      {"/wbc/walking/max_step_width", limits.max_step_width},
      {"/wbc/walking/min_step_width", limits.min_step_width},
      {"/wbc/walking/nominal_step_width", limits.nominal_step_width},
      {"/wbc/walking/max_step_yaw_deg", limits.max_step_yaw_deg},
      {"/wbc/walking/default_swing_duration", limits.default_swing_duration},
      {"/wbc/walking/default_transfer_duration", limits.default_transfer_duration},
      {"/wbc/leg_weight_shift_time", limits.leg_weight_shift_time}};
  for (const auto& [name, published] : expected) {
    double configured = 0.0;
    ASSERT_TRUE(ros::param::get(name, configured)) << name;
    EXPECT_DOUBLE_EQ(published, configured) << name;
  }
  EXPECT_LE(limits.planned_step_length, limits.max_step_length);
}

TEST(WbcLegs, LiftsTheLeftFootFiveCentimetersOnTheRightLegAndPutsItBack) {
  const Eigen::Isometry3d right = client().framePose("right_sole_frame");
  const Eigen::Isometry3d left_before = client().framePose("left_sole_frame");
  const double standing_pelvis = client().framePose("pelvis").translation().z();
  client().send(WbcTestClient::taskspace("lift", BodyPartCommand::LEFT_LEG, "left_sole_frame",
                                         Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.05)), 2.0));
  auto status = client().waitDone("lift", 20.0);
  ASSERT_EQ(status.status, CommandStatus::COMPLETED) << status.reason;
  EXPECT_LT(status.position_error, 0.005);
  const Eigen::Isometry3d left_up = client().framePose("left_sole_frame");
  EXPECT_NEAR(left_up.translation().z() - left_before.translation().z(), 0.05, 0.01);
  // Balanced on the right foot: the pelvis is over it, not between the feet.
  const Eigen::Vector3d pelvis = client().framePose("pelvis").translation();
  EXPECT_LT((pelvis - right.translation()).head<2>().norm(), 0.06);

  client().send(WbcTestClient::taskspace("lower", BodyPartCommand::LEFT_LEG, "world", left_before, 2.0));
  status = client().waitDone("lower", 20.0);
  ASSERT_EQ(status.status, CommandStatus::COMPLETED) << status.reason;
  BodyPartCommand hold;
  hold.command_id = "give back";
  hold.part = BodyPartCommand::LEFT_LEG;
  hold.mode = BodyPartCommand::HOLD;
  client().send(hold);
  ASSERT_EQ(client().waitDone("give back", 10.0).status, CommandStatus::COMPLETED);
  // Both feet carry the robot again: the pelvis comes back between them.
  const Eigen::Vector3d middle = 0.5 * (left_before.translation() + right.translation());
  ASSERT_TRUE(WbcTestClient::waitFor(
      [&] { return (client().framePose("pelvis").translation() - middle).head<2>().norm() < 0.04; }, 10.0));
  EXPECT_LT((client().framePose("left_sole_frame").translation() - left_before.translation()).norm(), 0.01);
  EXPECT_GT(client().lowestPelvisHeight(), standing_pelvis - 0.03);  // it never sagged
}

}  // namespace
}  // namespace humanoid_wbc::test
