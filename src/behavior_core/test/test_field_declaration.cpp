// A type declares each field once; JSON I/O, checks and rounding come from that declaration.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_node_types.h"

using namespace behavior_core;
using nlohmann::ordered_json;

TEST(FieldDeclaration, BaseFieldsComeFirstThenTypeFieldsInDeclarationOrder) {
  test_support::TestReach reach;
  std::vector<std::string> names;
  for (const auto& field : reach.fields().all()) names.push_back(field->name());
  std::vector<std::string> expected{
      "name",    "notes",         "executeAfter", "x", "yawDeg", "trajectoryDuration", "side", "holdPoseInWorld",
      "retries", "jointAnglesDeg"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(reach.fields().find("yawDeg")->spec().unit, Unit::Degrees);
  EXPECT_EQ(reach.fields().find("side")->spec().kind, FieldKind::Choice);
  EXPECT_EQ(reach.fields().find("executeAfter")->spec().kind, FieldKind::NodeReference);
}

TEST(FieldDeclaration, ReadingWritesTheBoundMember) {
  test_support::TestReach reach;
  EXPECT_EQ(reach.fields().find("x")->read(ordered_json(0.25)), "");
  EXPECT_DOUBLE_EQ(reach.x, 0.25);
  EXPECT_EQ(reach.fields().find("side")->read(ordered_json("right")), "");
  EXPECT_EQ(reach.side, "right");
  EXPECT_EQ(reach.fields().find("jointAnglesDeg")->read(ordered_json::parse("[1, 2.5]")), "");
  EXPECT_EQ(reach.joint_angles, (std::vector<double>{1.0, 2.5}));
}

TEST(FieldDeclaration, RoundsMetersToMillimetersAndDegreesToHundredths) {
  test_support::TestReach reach;
  reach.x = 0.1349159123;
  reach.yaw_deg = 12.345678;
  reach.trajectory_duration = 2.00049;
  reach.joint_angles = {10.004, -0.001};
  ordered_json x, yaw, duration, joints;
  reach.fields().find("x")->write(x);
  reach.fields().find("yawDeg")->write(yaw);
  reach.fields().find("trajectoryDuration")->write(duration);
  reach.fields().find("jointAnglesDeg")->write(joints);
  EXPECT_EQ(x.dump(), "0.135");
  EXPECT_EQ(yaw.dump(), "12.35");
  EXPECT_EQ(duration.dump(), "2.0");
  EXPECT_EQ(joints.dump(), "[10.0,0.0]");
}

TEST(FieldDeclaration, IllTypedValuesAreRefusedWithAReasonAndChangeNothing) {
  test_support::TestReach reach;
  reach.x = 0.5;
  EXPECT_EQ(reach.fields().find("x")->read(ordered_json("far")), "expected a number, got string \"far\"");
  EXPECT_DOUBLE_EQ(reach.x, 0.5);
  EXPECT_EQ(reach.fields().find("side")->read(ordered_json("middle")), "'middle' is not one of: left, right");
  EXPECT_EQ(reach.side, "left");
  EXPECT_EQ(reach.fields().find("yawDeg")->read(ordered_json(270.0)), "270.0 is above the maximum 180.0");
  EXPECT_EQ(reach.fields().find("trajectoryDuration")->read(ordered_json(-1.0)), "-1.0 is below the minimum 0.0");
  EXPECT_EQ(reach.fields().find("retries")->read(ordered_json(1.5)), "expected an integer, got number 1.5");
  EXPECT_EQ(reach.fields().find("holdPoseInWorld")->read(ordered_json(1)), "expected true or false, got number 1");
  EXPECT_EQ(reach.fields().find("jointAnglesDeg")->read(ordered_json::parse("[1, \"a\"]")),
            "element 1: expected a number, got string \"a\"");
  EXPECT_TRUE(reach.joint_angles.empty());
}

TEST(FieldDeclaration, NominalDurationComesFromDurationFields) {
  test_support::TestReach reach;
  reach.trajectory_duration = 2.5;
  EXPECT_DOUBLE_EQ(reach.nominalDuration(), 2.5);
  test_support::TestJump jump;
  EXPECT_DOUBLE_EQ(jump.nominalDuration(), 1.0);
}
