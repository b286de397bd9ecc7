#include "bullet_sim/joint_servo.h"

#include <gtest/gtest.h>

using namespace bullet_sim;

TEST(JointServo, TorqueIsPdPlusFeedForwardClamped) {
  JointTarget t{1.0, 0.5, 2.0, 10.0, 3.0};
  EXPECT_DOUBLE_EQ(servoTorque(t, 0.5, 0.0, 100.0), 10.0 * 0.5 + 3.0 * 0.5 + 2.0);
  EXPECT_DOUBLE_EQ(servoTorque(t, -10.0, 0.0, 20.0), 20.0);
  EXPECT_DOUBLE_EQ(servoTorque(t, 20.0, 0.0, 20.0), -20.0);
}

TEST(JointServo, BankCommandsNamedJointsOnly) {
  JointServoBank bank({"a", "b", "c"}, {5.0, 5.0, 5.0});
  std::string error;
  ASSERT_TRUE(bank.command({"c", "a"}, {1.0, 2.0}, {}, {}, {10.0, 1.0}, {}, &error)) << error;
  std::vector<double> tau;
  bank.torques({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, tau);
  ASSERT_EQ(tau.size(), 3u);
  EXPECT_DOUBLE_EQ(tau[0], 2.0);  // a: kp 1 * 2
  EXPECT_DOUBLE_EQ(tau[1], 0.0);  // b: never commanded -> limp
  EXPECT_DOUBLE_EQ(tau[2], 5.0);  // c: kp 10 * 1, clamped to 5
}

TEST(JointServo, BankRejectsBadCommandsWithoutChangingState) {
  JointServoBank bank({"a", "b"}, {5.0, 5.0});
  std::string error;
  ASSERT_TRUE(bank.command({"a"}, {}, {}, {1.0}, {}, {}, &error));
  EXPECT_FALSE(bank.command({"a", "zz"}, {}, {}, {3.0, 3.0}, {}, {}, &error));
  EXPECT_NE(error.find("zz"), std::string::npos);
  EXPECT_FALSE(bank.command({"a", "b"}, {1.0}, {}, {}, {}, {}, &error));
  EXPECT_DOUBLE_EQ(bank.target(0).effort, 1.0);
}

TEST(JointServo, CopyTargetsMatchesByName) {
  JointServoBank a({"x", "y"}, {5.0, 5.0}), b({"y", "z"}, {5.0, 5.0});
  ASSERT_TRUE(a.command({"y"}, {0.5}, {}, {}, {2.0}, {}, nullptr));
  b.copyTargets(a);
  EXPECT_DOUBLE_EQ(b.target(0).position, 0.5);
  EXPECT_DOUBLE_EQ(b.target(0).kp, 2.0);
  EXPECT_DOUBLE_EQ(b.target(1).kp, 0.0);
}
