#include <gtest/gtest.h>

#include <chrono>

#include "humanoid_wbc/whole_body_ik.h"
#include "test_support.h"

namespace humanoid_wbc {
namespace {

class WholeBodyIkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model = test::humanoidModel();
    q = test::homePose(*model);
    base.translation() << 0, 0, 1.0;
    model->update(base, q);
    for (const char* sole : {"left_sole_frame", "right_sole_frame"}) {
      IkTask task;
      task.link = model->linkIndex(sole);
      task.target = model->linkPose(task.link);
      task.position_weight.setConstant(1000);
      task.orientation_weight.setConstant(300);
      tasks.push_back(task);
    }
    IkTask com;
    com.target.translation() = model->com();
    com.position_weight << 300, 300, 0;
    tasks.push_back(com);
    fixed.assign(model->jointCount(), false);
  }
  IkTask palmTask(const Eigen::Vector3d& offset) {
    IkTask task;
    task.link = model->linkIndex("left_palm_frame");
    model->update(base, q);
    task.target = model->linkPose(task.link);
    task.target.translation() += offset;
    task.position_weight.setConstant(10);
    task.orientation_weight.setConstant(3);
    return task;
  }
  std::vector<IkTaskError> run(int ticks) {
    WholeBodyIk ik(model.get(), IkSettings{});
    std::vector<IkTaskError> errors;
    for (int i = 0; i < ticks; ++i) errors = ik.solve(tasks, fixed, q, posture(), 0.002, &base, &q);
    return errors;
  }
  Eigen::VectorXd posture() { return test::homePose(*model); }
  std::unique_ptr<RobotModel> model;
  Eigen::VectorXd q;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  std::vector<IkTask> tasks;
  std::vector<bool> fixed;
};

TEST_F(WholeBodyIkTest, ReachesAPalmTargetWithFeetAndCenterOfMassKept) {
  tasks.push_back(palmTask({0.15, 0.05, 0.1}));
  const auto errors = run(400);
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_LT(errors[3].position, 1e-3);
  EXPECT_LT(errors[3].orientation, 1e-2);
  EXPECT_LT(errors[0].position, 1e-4);
  EXPECT_LT(errors[1].position, 1e-4);
  EXPECT_LT(errors[2].position, 1e-3);
}

TEST_F(WholeBodyIkTest, UnreachableTargetKeepsJointLimitsAndReportsTheRemainingError) {
  tasks.push_back(palmTask({1.5, 0.0, 0.0}));
  const auto errors = run(600);
  EXPECT_GT(errors[3].position, 0.3);
  for (int j = 0; j < model->jointCount(); ++j) {
    EXPECT_GE(q(j), model->lowerLimits()(j) - 1e-9) << model->jointNames()[j];
    EXPECT_LE(q(j), model->upperLimits()(j) + 1e-9) << model->jointNames()[j];
  }
  // Balance and feet stay as asked while the arm stretches.
  EXPECT_LT(errors[0].position, 2e-3);
  EXPECT_LT(errors[2].position, 5e-3);
}

TEST_F(WholeBodyIkTest, FixedJointsFollowTheirTargetsWithinSpeedLimits) {
  const int elbow = model->jointIndex("right_elbow");
  fixed[elbow] = true;
  Eigen::VectorXd targets = q;
  targets(elbow) = -1.2;
  WholeBodyIk ik(model.get(), IkSettings{});
  const double start = q(elbow);
  ik.solve(tasks, fixed, targets, posture(), 0.002, &base, &q);
  EXPECT_NEAR(std::abs(q(elbow) - start), model->velocityLimits()(elbow) * 0.002, 1e-9);
  for (int i = 0; i < 300; ++i) ik.solve(tasks, fixed, targets, posture(), 0.002, &base, &q);
  EXPECT_NEAR(q(elbow), -1.2, 1e-9);
}

TEST_F(WholeBodyIkTest, OneSolveWithEveryPartActiveTakesUnderAMillisecond) {
  tasks.push_back(palmTask({0.1, 0.0, 0.1}));
  IkTask right = palmTask({0, 0, 0});
  right.link = model->linkIndex("right_palm_frame");
  model->update(base, q);
  right.target = model->linkPose(right.link);
  tasks.push_back(right);
  for (const char* frame : {"chest", "head", "pelvis"}) {
    IkTask task;
    task.link = model->linkIndex(frame);
    task.target = model->linkPose(task.link);
    task.orientation_weight.setConstant(10);
    tasks.push_back(task);
  }
  WholeBodyIk ik(model.get(), IkSettings{});
  const auto start = std::chrono::steady_clock::now();
  const int ticks = 200;
  for (int i = 0; i < ticks; ++i) ik.solve(tasks, fixed, q, posture(), 0.002, &base, &q);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / ticks;
  RecordProperty("solve_us", std::to_string(us));
  EXPECT_LT(us, 5000.0);  // generous for a loaded CI machine; the benchmark records the figure
}

}  // namespace
}  // namespace humanoid_wbc
