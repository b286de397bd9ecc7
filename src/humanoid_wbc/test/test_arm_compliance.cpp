// The hands' goal leash (arm_compliance/max_goal_lead) and the balance diagnostics, in the
// controller loop with a robot whose right arm is held still (a door that does not follow).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "controller_loop.h"
#include "humanoid_wbc/balance_monitor.h"

namespace humanoid_wbc {
namespace {

using test::ControllerLoop;

class BlockedArm : public ControllerLoop {
 protected:
  // Sends a goal 0.25 m ahead of the right palm and ticks for `seconds` with the measured right
  // arm held where it starts; returns the model palm's distance from the measured one.
  double modelAheadOfHeldHand(double lead, double seconds) {
    ControllerParameters parameters = test::testParameters(*test::humanoidModel());
    parameters.arm_max_goal_lead = lead;
    restartWith(parameters);
    const Eigen::VectorXd held = state.q;
    std::vector<int> arm;
    for (const std::string& joint : bodyPartInfo(BodyPart::RightArm).joints)
      arm.push_back(controller->model().jointIndex(joint));
    controller->submit(palmGoal("pull", BodyPart::RightArm, {0.25, 0.0, 0.0}));
    for (double t = 0; t < seconds; t += 0.002) {
      tick();
      for (int j : arm) state.q(j) = held(j);
    }
    const int palm = controller->model().linkIndex("right_palm_frame");
    return (controller->model().linkPose(palm).translation() - controller->measuredModel().linkPose(palm).translation())
        .norm();
  }
};

TEST_F(BlockedArm, AHeldBackHandDragsItsGoalWithinTheLeash) {
  EXPECT_GT(modelAheadOfHeldHand(0.0, 1.5), 0.15);  // without it the IK goes all the way
  EXPECT_LT(modelAheadOfHeldHand(0.05, 1.5), 0.06);
}

TEST_F(ControllerLoop, BalanceDiagnosticsFollowTheMeasuredRobot) {
  for (int i = 0; i < 50; ++i) tick();
  const BalanceSample& sample = controller->balance().sample();
  EXPECT_LT((sample.com - controller->measuredModel().com()).norm(), 1e-9);
  const double height = sample.com.z() - 0.5 * (sample.soles[0].translation().z() + sample.soles[1].translation().z());
  const Eigen::Vector2d capture = (sample.com + sample.com_velocity / std::sqrt(9.81 / height)).head<2>();
  EXPECT_LT((sample.capture_point - capture).norm(), 1e-3);
  const std::string labels = BalanceMonitor::labels();
  EXPECT_EQ(controller->balance().flatten().size(),
            static_cast<size_t>(std::count(labels.begin(), labels.end(), ',') + 1));
}

}  // namespace
}  // namespace humanoid_wbc
