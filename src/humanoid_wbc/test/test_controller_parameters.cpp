// checkControllerParameters: the walking checks and the controller's own (planned stride, weight
// shift) name what is wrong.
#include <gtest/gtest.h>

#include "humanoid_wbc/controller_parameters.h"

namespace humanoid_wbc {
namespace {

TEST(ControllerParameterChecks, TheDefaultsAreUsable) { EXPECT_EQ(checkControllerParameters({}), ""); }

TEST(ControllerParameterChecks, ThePlannedStrideMayNotExceedTheLongestStep) {
  ControllerParameters p;
  p.walking.max_step_length = 0.45;
  p.planned_step_length = 0.45;
  EXPECT_EQ(checkControllerParameters(p), "");
  p.planned_step_length = 0.5;
  EXPECT_EQ(checkControllerParameters(p),
            "walking parameter planned_step_length (0.500 m) exceeds max_step_length (0.450 m)");
  p.planned_step_length = 0.0;
  EXPECT_NE(checkControllerParameters(p).find("planned_step_length must be a positive number"), std::string::npos);
}

TEST(ControllerParameterChecks, WalkingParametersAreCheckedToo) {
  ControllerParameters p;
  p.walking.com_height = -1.0;
  EXPECT_NE(checkControllerParameters(p).find("com_height"), std::string::npos);
  p = ControllerParameters();
  p.leg_weight_shift_time = -0.5;
  EXPECT_NE(checkControllerParameters(p).find("leg_weight_shift_time"), std::string::npos);
}

}  // namespace
}  // namespace humanoid_wbc
