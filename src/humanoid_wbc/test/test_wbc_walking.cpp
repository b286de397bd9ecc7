// Walking on the real simulator without the pelvis support (world open_floor): a 0.3 m side step,
// 1 m straight in 0.2 m strides while an arm swings forward and back and the neck turns, a 90 deg
// turn in place, 2 m straight in 0.29 m strides, 1.6 m in 0.4 m strides with slower steps, then
// 2 m in the planners' stride at the default timing. Each plan must
// complete without a fall, with both feet within 2 cm / 3 deg of where the plan's last steps put
// them (the controller's corrective steps end it there).
// Tests run in order on one robot. wbc_doorway.test runs WalksThroughADoorway alone, in world
// doorway_posts.
#include <gtest/gtest.h>

#include <cmath>

#include "wbc_test_client.h"

namespace humanoid_wbc::test {
namespace {

using behavior_msgs::BodyPartCommand;
using behavior_msgs::CommandStatus;
using behavior_msgs::Footstep;
using behavior_msgs::FootstepPlan;

constexpr double kStepWidth = 0.18;
// The target; the controller corrects to 1 cm / 1.5 deg (stance_correction).
constexpr double kFootTolerance = 0.02;  // m
constexpr double kFootToleranceDeg = 3.0;

struct Stance {
  Eigen::Vector2d middle;
  double yaw;
};

double yawOf(const Eigen::Isometry3d& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }

Stance currentStance() {
  const Eigen::Isometry3d left = client().framePose("left_sole_frame"), right = client().framePose("right_sole_frame");
  const double yaw = yawOf(left) + 0.5 * std::remainder(yawOf(right) - yawOf(left), 2 * M_PI);
  return {0.5 * (left.translation() + right.translation()).head<2>(), yaw};
}

Footstep footstep(uint8_t side, const Eigen::Vector2d& middle, double yaw) {
  const double lateral = (side == Footstep::LEFT ? 0.5 : -0.5) * kStepWidth;
  Footstep step;
  step.side = side;
  step.sole_pose.header.frame_id = "world";
  step.sole_pose.pose.position.x = middle.x() - std::sin(yaw) * lateral;
  step.sole_pose.pose.position.y = middle.y() + std::cos(yaw) * lateral;
  step.sole_pose.pose.orientation.z = std::sin(yaw / 2);
  step.sole_pose.pose.orientation.w = std::cos(yaw / 2);
  return step;
}

// Steps so the stance midpoint moves to `middle` facing `yaw`, alternating feet, `count` steps
// interpolating the way, then the trailing foot closes beside the last one.
FootstepPlan plan(const std::string& id, const Stance& from, const Eigen::Vector2d& middle, double yaw, int count,
                  uint8_t first) {
  FootstepPlan out;
  out.command_id = id;
  out.queue_mode = FootstepPlan::QUEUE;
  uint8_t side = first;
  for (int i = 1; i <= count + 1; ++i) {
    const double s = std::min(1.0, static_cast<double>(i) / count);
    out.footsteps.push_back(footstep(side, from.middle + s * (middle - from.middle), from.yaw + s * (yaw - from.yaw)));
    side = side == Footstep::LEFT ? Footstep::RIGHT : Footstep::LEFT;
  }
  return out;
}

// Sideways: the leading foot steps out, the other follows, in pairs of steps (the feet never cross).
FootstepPlan sidePlan(const std::string& id, const Stance& from, const Eigen::Vector2d& middle, int pairs) {
  FootstepPlan out;
  out.command_id = id;
  out.queue_mode = FootstepPlan::QUEUE;
  const bool leftward = (middle - from.middle).dot(Eigen::Vector2d(-std::sin(from.yaw), std::cos(from.yaw))) > 0;
  for (int k = 1; k <= pairs; ++k) {
    const Eigen::Vector2d at = from.middle + (static_cast<double>(k) / pairs) * (middle - from.middle);
    out.footsteps.push_back(footstep(leftward ? Footstep::LEFT : Footstep::RIGHT, at, from.yaw));
    out.footsteps.push_back(footstep(leftward ? Footstep::RIGHT : Footstep::LEFT, at, from.yaw));
  }
  return out;
}

// After the plan: both soles (tf) where its last two steps put them.
void expectFeetOnPlan(const FootstepPlan& p) {
  for (size_t i = p.footsteps.size() - 2; i < p.footsteps.size(); ++i) {
    const Footstep& step = p.footsteps[i];
    const Eigen::Isometry3d sole =
        client().framePose(step.side == Footstep::LEFT ? "left_sole_frame" : "right_sole_frame");
    Eigen::Isometry3d planned;
    tf2::fromMsg(step.sole_pose.pose, planned);
    const double error = (sole.translation() - planned.translation()).head<2>().norm();
    const double yaw_error = std::abs(std::remainder(yawOf(sole) - yawOf(planned), 2 * M_PI)) * 180 / M_PI;
    EXPECT_LT(error, kFootTolerance) << p.command_id << " step " << i;
    EXPECT_LT(yaw_error, kFootToleranceDeg) << p.command_id << " step " << i;
    ::testing::Test::RecordProperty(p.command_id + "_step" + std::to_string(i) + "_error_m", std::to_string(error));
    std::printf("%s step %zu: foot error %.3f m, %.1f deg\n", p.command_id.c_str(), i, error, yaw_error);
  }
}

// Sends the plan and waits for it: completed, never fallen, the feet on the plan (as the
// controller reports too).
void walkAndExpectFeetOnPlan(const FootstepPlan& p, double timeout) {
  client().send(p);
  const auto status = client().waitDone(p.command_id, timeout);
  ASSERT_EQ(status.status, CommandStatus::COMPLETED) << status.reason;
  EXPECT_GT(client().lowestPelvisHeight(), 0.9);
  expectFeetOnPlan(p);
  EXPECT_LT(status.position_error, kFootTolerance) << p.command_id;
  EXPECT_LT(status.orientation_error_deg, kFootToleranceDeg) << p.command_id;
}

TEST(WbcWalking, ControllerComesUp) {
  ASSERT_TRUE(client().waitForController(60.0));
  // Settled after the first weight shift of the start.
  ros::Time start = ros::Time::now();
  ASSERT_TRUE(WbcTestClient::waitFor([&] { return (ros::Time::now() - start).toSec() > 1.5; }, 30.0));
}

TEST(WbcWalking, SideStepsThirtyCentimeters) {
  const Stance start = currentStance();
  const Eigen::Vector2d left(-std::sin(start.yaw), std::cos(start.yaw));
  walkAndExpectFeetOnPlan(sidePlan("side", start, start.middle + 0.3 * left, 2), 60.0);
}

TEST(WbcWalking, WalksOneMeterStraightWhileAnArmSwingsAndTheNeckTurns) {
  const Stance start = currentStance();
  const Eigen::Vector2d heading(std::cos(start.yaw), std::sin(start.yaw));
  const FootstepPlan straight = plan("straight", start, start.middle + 1.0 * heading, start.yaw, 5, Footstep::LEFT);
  client().send(straight);
  ASSERT_TRUE(WbcTestClient::waitFor(
      [] { return client().hasStatus("straight") && client().status("straight").status == CommandStatus::EXECUTING; },
      30.0));
  // The controller says when it expects to be done: after the start, at least the plan's steps
  // at the default timing (its corrective steps come on top).
  const CommandStatus executing = client().status("straight");
  double swing = 0.0, transfer = 0.0;
  ASSERT_TRUE(ros::param::get("/wbc/walking/default_swing_duration", swing));
  ASSERT_TRUE(ros::param::get("/wbc/walking/default_transfer_duration", transfer));
  const double steps = static_cast<double>(straight.footsteps.size());
  EXPECT_GE((executing.expected_completion - executing.header.stamp).toSec(), steps * swing + (steps - 1) * transfer)
      << "expected completion " << executing.expected_completion << ", status at " << executing.header.stamp;
  // Body-part motions while walking: the right arm swings forward and, queued, back to its home
  // posture (held forward, it would reach the door at the end of the walk), and the head turns.
  // All must finish, and the swing's reaction must not turn the robot off its heading.
  client().send(
      WbcTestClient::jointspace("swing", BodyPartCommand::RIGHT_ARM, {-0.8, -0.3, 0.0, -1.2, 0.0, 0.0, 0.0}, 1.5));
  BodyPartCommand back =
      WbcTestClient::jointspace("swing back", BodyPartCommand::RIGHT_ARM, {0.0, -0.15, 0.0, -0.4, 0.0, 0.0, 0.0}, 1.5);
  back.queue_mode = BodyPartCommand::QUEUE;
  client().send(back);
  client().send(WbcTestClient::jointspace("look", BodyPartCommand::NECK, {0.4, 0.3}, 2.0));
  for (const char* id : {"swing", "swing back", "look"}) {
    const auto motion = client().waitDone(id, 30.0);
    EXPECT_EQ(motion.status, CommandStatus::COMPLETED) << id << ": " << motion.reason;
  }
  const auto status = client().waitDone("straight", 90.0);
  ASSERT_EQ(status.status, CommandStatus::COMPLETED) << status.reason;
  EXPECT_GT(client().lowestPelvisHeight(), 0.9);
  expectFeetOnPlan(straight);
  const Stance end = currentStance();
  EXPECT_GT((end.middle - start.middle).dot(heading), 0.85);
  EXPECT_LT(std::abs(std::remainder(end.yaw - start.yaw, 2 * M_PI)) * 180 / M_PI, kFootToleranceDeg);
}

TEST(WbcWalking, TurnsNinetyDegreesInPlace) {
  const Stance start = currentStance();
  // Five 18 deg steps leading with the left foot (the turn is to the left), then the right closes.
  walkAndExpectFeetOnPlan(plan("turn", start, start.middle, start.yaw + M_PI / 2, 5, Footstep::LEFT), 60.0);
  const Stance end = currentStance();
  EXPECT_NEAR(std::remainder(end.yaw - start.yaw, 2 * M_PI) * 180 / M_PI, 90.0, kFootToleranceDeg);
}

TEST(WbcWalking, WalksTwoMetersStraight) {
  const Stance start = currentStance();
  const Eigen::Vector2d heading(std::cos(start.yaw), std::sin(start.yaw));
  walkAndExpectFeetOnPlan(plan("two meters", start, start.middle + 2.0 * heading, start.yaw, 7, Footstep::LEFT), 90.0);
  EXPECT_GT((currentStance().middle - start.middle).dot(heading), 1.8);
}

// The paper's Alex takes about 0.4 m steps; this robot does with slower steps than its defaults.
TEST(WbcWalking, WalksFortyCentimeterStridesWithSlowerSteps) {
  const Stance start = currentStance();
  const Eigen::Vector2d heading(std::cos(start.yaw), std::sin(start.yaw));
  FootstepPlan strides = plan("strides", start, start.middle + 1.6 * heading, start.yaw, 4, Footstep::LEFT);
  for (Footstep& step : strides.footsteps) {
    step.swing_duration = 0.9;
    step.transfer_duration = 0.4;
  }
  walkAndExpectFeetOnPlan(strides, 90.0);
  EXPECT_GT((currentStance().middle - start.middle).dot(heading), 1.5);
}

// Walk goals plan the controller's planned_step_length (0.4 m) at its default timing: 2 m so.
TEST(WbcWalking, WalksTwoMetersInThePlannersStrideAtTheDefaultTiming) {
  double stride = 0.0;
  ASSERT_TRUE(ros::param::get("/wbc/walking/planned_step_length", stride));
  const Stance start = currentStance();
  const Eigen::Vector2d heading(std::cos(start.yaw), std::sin(start.yaw));
  const int steps = static_cast<int>(std::ceil(2.0 / stride - 1e-9));
  const Eigen::Vector2d goal = start.middle + 2.0 * heading;
  walkAndExpectFeetOnPlan(plan("planned strides", start, goal, start.yaw, steps, Footstep::LEFT), 90.0);
  EXPECT_GT((currentStance().middle - start.middle).dot(heading), 1.8);
}

// World doorway_posts: two fixed posts 0.91 m apart, 1 m ahead. Through them, 2 m straight in
// 0.29 m strides.
TEST(WbcWalking, WalksThroughADoorway) {
  behavior_msgs::SimObjectState left_post, right_post;
  ASSERT_TRUE(WbcTestClient::waitFor(
      [&] { return client().truth("left_post", &left_post) && client().truth("right_post", &right_post); }, 10.0));
  const Stance start = currentStance();
  const Eigen::Vector2d heading(std::cos(start.yaw), std::sin(start.yaw));
  const Eigen::Vector2d doorway(0.5 * (left_post.pose.position.x + right_post.pose.position.x),
                                0.5 * (left_post.pose.position.y + right_post.pose.position.y));
  ASSERT_NEAR((doorway - start.middle).dot(heading), 1.0, 0.05) << "the posts are not 1 m ahead";
  walkAndExpectFeetOnPlan(plan("doorway", start, start.middle + 2.0 * heading, start.yaw, 7, Footstep::LEFT), 90.0);
  const Stance end = currentStance();
  EXPECT_GT((end.middle - start.middle).dot(heading), 1.8);  // past the posts
  // Still between the posts' lines: it went through, not around.
  const Eigen::Vector2d left_of_heading(-heading.y(), heading.x());
  EXPECT_LT(std::abs((end.middle - doorway).dot(left_of_heading)), 0.2);
  // The fixed posts still stand where the world put them.
  behavior_msgs::SimObjectState left_after;
  ASSERT_TRUE(client().truth("left_post", &left_after));
  EXPECT_NEAR(left_after.pose.position.y, left_post.pose.position.y, 1e-3);
}

}  // namespace
}  // namespace humanoid_wbc::test
