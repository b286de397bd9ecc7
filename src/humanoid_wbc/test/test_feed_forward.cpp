// FeedForward: gravity with the floor carrying the weight on the soles in contact, the ankles
// damping the body's sway, and the swing leg's inertia only while a foot is in the air.
#include <gtest/gtest.h>

#include "humanoid_wbc/feed_forward.h"
#include "test_support.h"

namespace humanoid_wbc {
namespace {

class FeedForwardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model = test::humanoidModel();
    parameters = test::testParameters(*model);
    q = test::homePose(*model);
    model->update(Eigen::Isometry3d::Identity(), q);
    for (const char* name : {"left_sole_frame", "right_sole_frame"}) sole.push_back(model->linkIndex(name));
    input.measured_com = model->com();
  }
  std::vector<int> legJoints(BodyPart leg) const {
    std::vector<int> joints;
    for (const std::string& joint : bodyPartInfo(leg).joints) joints.push_back(model->jointIndex(joint));
    return joints;
  }
  std::unique_ptr<RobotModel> model;
  ControllerParameters parameters;
  Eigen::VectorXd q;
  std::vector<int> sole;
  FeedForwardInput input;
};

TEST_F(FeedForwardTest, GravityWithTheWeightSharedByTheSoles) {
  FeedForward feed_forward(*model, parameters);
  input.left_share = 0.3;
  const Eigen::VectorXd effort = feed_forward.torques(*model, *model, input);
  const Eigen::Vector3d weight(0, 0, 9.81 * model->mass());
  const Eigen::VectorXd expected = model->gravityTorques({{sole[0], 0.3 * weight}, {sole[1], 0.7 * weight}})
                                       .cwiseMax(-model->effortLimits())
                                       .cwiseMin(model->effortLimits());
  EXPECT_LT((effort - expected).norm(), 1e-9);
  EXPECT_GT(effort.norm(), 1.0);
}

TEST_F(FeedForwardTest, NothingWhenEveryPartIsOff) {
  parameters.gravity_compensation = false;
  FeedForward feed_forward(*model, parameters);
  EXPECT_DOUBLE_EQ(feed_forward.torques(*model, *model, input).norm(), 0.0);
}

TEST_F(FeedForwardTest, TheAnklesDampTheSwayOnlyWhenTheComStraysFromThePlan) {
  parameters.gravity_compensation = false;
  parameters.ankle_sway_damping = 50.0;
  FeedForward feed_forward(*model, parameters);
  input.measured_com_velocity = input.com_velocity_reference = Eigen::Vector3d(0.1, 0, 0);
  EXPECT_DOUBLE_EQ(feed_forward.torques(*model, *model, input).norm(), 0.0);
  input.measured_com_velocity = Eigen::Vector3d(0.2, 0, 0);  // swaying forward faster than planned
  const Eigen::VectorXd effort = feed_forward.torques(*model, *model, input);
  const int ankle = model->jointIndex("left_ankle_pitch");
  EXPECT_GT(std::abs(effort(ankle)), 0.1);
  EXPECT_DOUBLE_EQ(effort(model->jointIndex("left_knee")), 0.0);  // only the ankles
  input.in_contact[0] = false;                                    // a foot in the air damps nothing
  EXPECT_DOUBLE_EQ(feed_forward.torques(*model, *model, input)(ankle), 0.0);
}

TEST_F(FeedForwardTest, TheSwingLegsInertiaOnlyWhileAFootIsInTheAir) {
  parameters.gravity_compensation = false;
  parameters.swing_inertia_feedforward = 1.0;
  FeedForward feed_forward(*model, parameters);
  const int hip = model->jointIndex("left_hip_pitch");
  // The left leg swings forward faster and faster; both feet down: no torque.
  Eigen::VectorXd effort;
  for (int i = 0; i < 50; ++i) {
    q(hip) -= 1e-4 * i;
    model->update(Eigen::Isometry3d::Identity(), q);
    effort = feed_forward.torques(*model, *model, input);
  }
  EXPECT_DOUBLE_EQ(effort.norm(), 0.0);
  input.in_contact[0] = false;
  q(hip) -= 1e-4 * 50;
  model->update(Eigen::Isometry3d::Identity(), q);
  effort = feed_forward.torques(*model, *model, input);
  double swing_leg = 0.0;
  for (int j : legJoints(BodyPart::LeftLeg)) swing_leg += std::abs(effort(j));
  EXPECT_GT(swing_leg, 0.1);
  for (int j : legJoints(BodyPart::RightLeg)) EXPECT_DOUBLE_EQ(effort(j), 0.0);
}

}  // namespace
}  // namespace humanoid_wbc
