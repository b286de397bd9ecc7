// The controller on the real simulator, standing without the pelvis support: hand goals,
// unreachable goals, override, unknown frames, a status heard late, a command sent twice, stop. Tests run in order on
// one robot.
#include <gtest/gtest.h>

#include "wbc_test_client.h"

namespace humanoid_wbc::test {
namespace {

using behavior_msgs::BodyPartCommand;
using behavior_msgs::CommandStatus;

double angleDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle() * 180.0 / M_PI;
}

TEST(WbcArms, ControllerComesUp) { ASSERT_TRUE(client().waitForController(60.0)); }

TEST(WbcArms, ReachableHandTargetWithin5mmAnd1deg) {
  // A pose the arm surely reaches: where a jointspace posture puts the palm.
  const std::vector<double> posture = {-0.7, 0.35, 0.2, -1.1, 0.1, 0.2, 0.0};
  auto status = client().waitDone("posture", 0.0);
  client().send(WbcTestClient::jointspace("posture", BodyPartCommand::LEFT_ARM, posture, 1.5));
  status = client().waitDone("posture", 20.0);
  ASSERT_EQ(status.status, CommandStatus::COMPLETED) << status.reason;
  const Eigen::Isometry3d goal = client().framePose("left_palm_frame");
  const std::vector<double> home = {0.0, 0.15, 0.0, -0.4, 0.0, 0.0, 0.0};
  client().send(WbcTestClient::jointspace("home", BodyPartCommand::LEFT_ARM, home, 1.5));
  ASSERT_EQ(client().waitDone("home", 20.0).status, CommandStatus::COMPLETED);
  ASSERT_GT((client().framePose("left_palm_frame").translation() - goal.translation()).norm(), 0.1);

  client().send(WbcTestClient::taskspace("reach", BodyPartCommand::LEFT_ARM, "world", goal, 1.5));
  status = client().waitDone("reach", 20.0);
  ASSERT_EQ(status.status, CommandStatus::COMPLETED) << status.reason;
  EXPECT_LE(status.position_error, 0.005);
  EXPECT_LE(status.orientation_error_deg, 1.0);
  // Independently of the controller's report: the palm as robot_state_publisher has it.
  ASSERT_TRUE(WbcTestClient::waitFor([&] { return true; }, 0.3));
  const Eigen::Isometry3d palm = client().framePose("left_palm_frame");
  EXPECT_LT((palm.translation() - goal.translation()).norm(), 0.007);
  EXPECT_LT(angleDeg(palm, goal), 1.5);
}

TEST(WbcArms, UnreachableTargetFailsWithItsRemainingError) {
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 0.3, -1.2, 0.3;  // 1.2 m to the right of the pelvis
  client().send(WbcTestClient::taskspace("far", BodyPartCommand::RIGHT_ARM, "pelvis", far, 1.5));
  const auto status = client().waitDone("far", 20.0);
  ASSERT_EQ(status.status, CommandStatus::FAILED);
  EXPECT_GT(status.position_error, 0.3);
  EXPECT_NE(status.reason.find("position error"), std::string::npos) << status.reason;
  EXPECT_NE(status.reason.find("out of reach"), std::string::npos) << status.reason;
  EXPECT_GT(client().pelvisHeight(), 0.9);  // it stretched without falling
}

TEST(WbcArms, OverrideAbortsTheHeldCommandAndQueueWaits) {
  client().send(WbcTestClient::jointspace("neck_slow", BodyPartCommand::NECK, {0.5, 0.3}, 4.0));
  ASSERT_TRUE(WbcTestClient::waitFor([] { return client().hasStatus("neck_slow"); }, 10.0));
  client().send(WbcTestClient::jointspace("neck_fast", BodyPartCommand::NECK, {-0.3, 0.1}, 0.8));
  auto queued = WbcTestClient::jointspace("neck_next", BodyPartCommand::NECK, {0.0, 0.0}, 0.8);
  queued.queue_mode = BodyPartCommand::QUEUE;
  client().send(queued);
  const auto slow = client().waitDone("neck_slow", 10.0);
  EXPECT_EQ(slow.status, CommandStatus::ABORTED);
  EXPECT_EQ(slow.reason, "replaced by neck_fast");
  EXPECT_EQ(client().waitDone("neck_fast", 10.0).status, CommandStatus::COMPLETED);
  const auto next = client().waitDone("neck_next", 10.0);
  EXPECT_EQ(next.status, CommandStatus::COMPLETED) << next.reason;
  const auto history = client().history("neck_next");
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(history.front(), CommandStatus::QUEUED);
}

TEST(WbcArms, UnknownFrameFailsAtOnceNamingIt) {
  client().send(WbcTestClient::taskspace("nowhere", BodyPartCommand::LEFT_ARM, "no_such_frame",
                                         Eigen::Isometry3d::Identity(), 1.0));
  const auto status = client().waitDone("nowhere", 3.0);
  ASSERT_EQ(status.status, CommandStatus::FAILED);
  EXPECT_NE(status.reason.find("no_such_frame"), std::string::npos) << status.reason;
}

TEST(WbcArms, AListenerThatMissedACommandsEndHearsItAgain) {
  client().send(WbcTestClient::jointspace("nod", BodyPartCommand::NECK, {0.2, 0.1}, 0.5));
  ASSERT_EQ(client().waitDone("nod", 10.0).status, CommandStatus::COMPLETED);
  // An executor whose status subscription comes up late (a loaded host) would have missed the
  // COMPLETED above: the controller says it again for a while after the command ended.
  std::atomic<bool> heard{false};
  ros::NodeHandle nh;
  ros::Subscriber late = nh.subscribe<CommandStatus>("wbc/command_status", 10, [&](const CommandStatus::ConstPtr& m) {
    if (m->command_id == "nod" && m->status == CommandStatus::COMPLETED) heard = true;
  });
  EXPECT_TRUE(WbcTestClient::waitFor([&] { return heard.load(); }, 5.0));
}

TEST(WbcArms, ACommandSentAgainUnderItsIdRunsOnceAndIsAnsweredAtOnce) {
  client().send(WbcTestClient::jointspace("shake", BodyPartCommand::NECK, {0.1, 0.1}, 0.5));
  ASSERT_EQ(client().waitDone("shake", 10.0).status, CommandStatus::COMPLETED);
  const auto first = client().history("shake");
  // What an executor that heard nothing of it sends again (here with another goal, to tell a rerun).
  const ros::Time resent = ros::Time::now();
  client().send(WbcTestClient::jointspace("shake", BodyPartCommand::NECK, {-0.3, 0.0}, 0.5));
  ASSERT_TRUE(WbcTestClient::waitFor([&] { return client().status("shake").header.stamp > resent; }, 5.0))
      << "no status after the resend";
  EXPECT_EQ(client().status("shake").status, CommandStatus::COMPLETED);
  EXPECT_EQ(client().history("shake"), first) << "run a second time";
}

TEST(WbcArms, StopAbortsAndHolds) {
  client().send(WbcTestClient::jointspace("bend", BodyPartCommand::SPINE, {0.0, 0.3, 0.0}, 5.0));
  ASSERT_TRUE(WbcTestClient::waitFor([] { return client().hasStatus("bend"); }, 10.0));
  client().stopAll();
  const auto status = client().waitDone("bend", 5.0);
  EXPECT_EQ(status.status, CommandStatus::ABORTED);
  EXPECT_GT(client().lowestPelvisHeight(), 0.9);  // never fell during the whole test
}

}  // namespace
}  // namespace humanoid_wbc::test
