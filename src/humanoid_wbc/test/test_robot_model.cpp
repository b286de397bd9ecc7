#include <gtest/gtest.h>

#include "test_support.h"

namespace humanoid_wbc {
namespace {

TEST(RobotModel, LoadsTheHumanoidWithItsWholeMass) {
  auto model = test::humanoidModel();
  ASSERT_TRUE(model);
  EXPECT_EQ(model->jointCount(), 43);  // 29 body, 2 neck, 12 fingers
  EXPECT_NEAR(model->mass(), 70.0, 5.0);
  EXPECT_GE(model->linkIndex("left_palm_frame"), 0);
  EXPECT_EQ(model->linkIndex("no_such_link"), -1);
  EXPECT_LT(model->lowerLimits()(model->jointIndex("left_knee")), model->upperLimits()(model->jointIndex("left_knee")));
}

TEST(RobotModel, RefusesAnUnknownBaseLink) {
  std::string error;
  EXPECT_FALSE(RobotModel::fromUrdf(test::humanoidUrdf(), "nowhere", &error));
  EXPECT_NE(error.find("nowhere"), std::string::npos);
}

class RobotModelJacobians : public ::testing::Test {
 protected:
  void SetUp() override {
    model = test::humanoidModel();
    q = test::homePose(*model);
    q(model->jointIndex("left_shoulder_pitch")) = -0.6;
    q(model->jointIndex("spine_yaw")) = 0.2;
    base.translation() << 0.3, -0.2, 1.0;
    base.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.3, 1).normalized()).toRotationMatrix();
  }
  // Finite-difference derivative of f along generalized direction i.
  template <typename F>
  Eigen::VectorXd numeric(int i, F f) {
    const double h = 1e-6;
    Eigen::VectorXd v = Eigen::VectorXd::Zero(model->dofCount());
    v(i) = 1.0;
    Eigen::Isometry3d b = base;
    Eigen::VectorXd qq = q;
    RobotModel::integrate(v, h, &b, &qq);
    model->update(b, qq);
    const Eigen::VectorXd plus = f();
    model->update(base, q);
    return (plus - f()) / h;
  }
  std::unique_ptr<RobotModel> model;
  Eigen::VectorXd q;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
};

TEST_F(RobotModelJacobians, CenterOfMassJacobianMatchesFiniteDifferences) {
  model->update(base, q);
  Eigen::MatrixXd jacobian;
  model->comJacobian(&jacobian);
  for (int i = 0; i < model->dofCount(); ++i) {
    const Eigen::VectorXd expected = numeric(i, [&] { return Eigen::VectorXd(model->com()); });
    EXPECT_LT((jacobian.col(i) - expected).norm(), 1e-4) << "column " << i;
  }
}

TEST_F(RobotModelJacobians, PalmJacobianMatchesFiniteDifferences) {
  const int palm = model->linkIndex("left_palm_frame");
  model->update(base, q);
  Eigen::MatrixXd jacobian;
  model->linkJacobian(palm, &jacobian);
  const Eigen::Isometry3d pose0 = model->linkPose(palm);
  for (int i = 0; i < model->dofCount(); ++i) {
    const Eigen::VectorXd linear = numeric(i, [&] { return Eigen::VectorXd(model->linkPose(palm).translation()); });
    EXPECT_LT((jacobian.block(0, i, 3, 1) - linear).norm(), 1e-4) << "column " << i;
  }
  (void)pose0;
}

TEST_F(RobotModelJacobians, GravityTorquesAreThePotentialEnergyGradient) {
  model->update(base, q);
  const Eigen::VectorXd tau = model->gravityTorques({});
  for (int j = 0; j < model->jointCount(); ++j) {
    const Eigen::VectorXd dcom = numeric(6 + j, [&] { return Eigen::VectorXd(model->com()); });
    EXPECT_NEAR(tau(j), model->mass() * 9.81 * dcom(2), 1e-2) << model->jointNames()[j];
  }
}

TEST_F(RobotModelJacobians, FeetCarryingTheWeightLoadTheKnees) {
  base = Eigen::Isometry3d::Identity();
  model->update(base, test::homePose(*model));
  const double half = 0.5 * model->mass() * 9.81;
  const Eigen::VectorXd tau = model->gravityTorques(
      {{model->linkIndex("left_sole_frame"), {0, 0, half}}, {model->linkIndex("right_sole_frame"), {0, 0, half}}});
  // Bent knees under the body's weight need tens of N m; the arms only carry themselves.
  EXPECT_GT(std::abs(tau(model->jointIndex("left_knee"))), 10.0);
  EXPECT_LT(std::abs(tau(model->jointIndex("left_elbow"))), 5.0);
}

TEST_F(RobotModelJacobians, InertialTorquesOfAUniformAccelerationOpposeItsGravityLikeLoad) {
  // Accelerating every link by a is what a gravity of -a would load the joints with, reversed.
  model->update(base, q);
  const Eigen::Vector3d a(1.5, -0.7, 2.0);
  const Eigen::VectorXd inertial = model->inertialTorques(std::vector<Eigen::Vector3d>(model->linkCount(), a));
  const Eigen::VectorXd gravity_like = model->gravityTorques({}, -a);
  for (int j = 0; j < model->jointCount(); ++j)
    EXPECT_NEAR(inertial(j), gravity_like(j), 1e-9) << model->jointNames()[j];
}

TEST_F(RobotModelJacobians, InertialTorquesOfOneLinkLoadOnlyTheJointsAboveIt) {
  model->update(base, q);
  const int foot = model->linkIndex("left_foot");
  ASSERT_GT(model->linkMass(foot), 0.0);
  std::vector<Eigen::Vector3d> acceleration(model->linkCount(), Eigen::Vector3d::Zero());
  acceleration[foot] = Eigen::Vector3d(3.0, 0.0, 0.0);  // the foot swinging forward
  const Eigen::VectorXd tau = model->inertialTorques(acceleration);
  EXPECT_EQ(tau(model->jointIndex("right_knee")), 0.0);
  EXPECT_EQ(tau(model->jointIndex("left_elbow")), 0.0);
  // The hip pitch swings the leg forward (the foot's m a, about 0.8 m below it).
  EXPECT_GT(std::abs(tau(model->jointIndex("left_hip_pitch"))), 0.3 * model->linkMass(foot) * 3.0);
}

}  // namespace
}  // namespace humanoid_wbc
