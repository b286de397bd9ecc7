// The sim node with ~seed and ~pelvis_support soft: the world is the one the seed draws, and the
// support's help is published.
#include "bullet_sim/world_description.h"

#include <behavior_msgs/SimObjectStateArray.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <mutex>

namespace {
std::mutex mutex;
behavior_msgs::SimObjectStateArray::ConstPtr truth;
geometry_msgs::WrenchStamped::ConstPtr support;

void onTruth(const behavior_msgs::SimObjectStateArray::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex);
  truth = m;
}

void onSupport(const geometry_msgs::WrenchStamped::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex);
  support = m;
}

template <typename Check>
bool waitFor(Check check, double wall_seconds = 20.0) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_seconds);
  while (ros::WallTime::now() < end && ros::ok()) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (check()) return true;
    }
    ros::WallDuration(0.01).sleep();
  }
  return false;
}
}  // namespace

TEST(SimSeedSupport, TheSeedDrawsTheWorldTheLibraryDraws) {
  std::string world_file;
  ASSERT_TRUE(ros::param::get("~world_file", world_file));
  const bullet_sim::WorldDescription expected = bullet_sim::randomized(bullet_sim::loadWorldFile(world_file), 7);
  const bullet_sim::ObjectDescription& table = expected.objects.at(0);
  ASSERT_EQ(table.name, "table");
  ASSERT_TRUE(waitFor([] { return truth != nullptr; }));
  std::lock_guard<std::mutex> lock(mutex);
  bool found = false;
  for (const auto& o : truth->objects)
    if (o.name == "table")  // static: exactly where the seed put it
    {
      found = true;
      EXPECT_NEAR(o.pose.position.x, table.pose.translation().x(), 1e-9);
      EXPECT_NEAR(o.pose.position.y, table.pose.translation().y(), 1e-9);
      EXPECT_NE(o.pose.position.x, 0.85);  // and not the nominal pose
    }
  EXPECT_TRUE(found);
}

TEST(SimSeedSupport, SoftSupportHoldsTheLimpRobotAndPublishesItsWrench) {
  ASSERT_TRUE(waitFor([] { return support && support->header.stamp.toSec() > 2.0; }));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_GT(support->wrench.force.z, 300.0);  // most of a limp 70 kg robot's weight
  for (const auto& o : truth->objects)
    if (o.name == "robot") EXPECT_GT(o.pose.position.z, 0.85);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_seed_support");
  ros::NodeHandle nh;
  ros::Subscriber a = nh.subscribe("/sim/ground_truth/objects", 5, onTruth);
  ros::Subscriber b = nh.subscribe("/sim/pelvis_support/wrench", 5, onSupport);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
