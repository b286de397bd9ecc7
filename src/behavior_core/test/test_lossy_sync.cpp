// Through a relay that drops 30% of messages both ways, two operators' edits still converge within 2 s.
#include <gtest/gtest.h>

#include <behavior_core/definition_fields.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>

#include "ros_test_support.h"
#include "tree_fingerprint.h"

using namespace behavior_core;
using namespace behavior_core::test_support;

namespace {

const char* kBehavior = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Wait", "name": "One", "duration": 1.0},
  {"type": "Wait", "name": "Two", "duration": 1.0},
  {"type": "Checkpoint", "name": "Three"}]})";

}  // namespace

TEST(LossySync, ThirtyPercentLossBothWaysConvergesWithinTwoSeconds) {
  PluginNodeTypeRegistry registry;
  TestBehaviors behaviors(kBehavior);
  auto executor = startExecutor("lossy_executor", behaviors);
  ros::NodeHandle handle;
  OperatorReplica a(handle, "/lossy", registry), b(handle, "/lossy", registry);
  ASSERT_TRUE(a.waitForSync(20.0));
  ASSERT_TRUE(b.waitForSync(5.0));
  // The three leaves above and the four the rounds add. Both replicas agreeing is not enough: the
  // last add goes to the executor by service, and until its snapshot arrives both agree on 6.
  const std::size_t all_leaves = 7;
  auto converged = [&] {
    return a.replica().synchronized() && b.replica().synchronized() && a.replica().pendingWrites() == 0 &&
           b.replica().pendingWrites() == 0 && a.replica().tree().leaves().size() == all_leaves &&
           fingerprint(a.replica().tree()) == fingerprint(b.replica().tree());
  };

  for (int round = 0; round < 10; ++round) {
    spinUntil([] { return false; }, 0.05);
    auto& tree = a.replica().tree();
    ASSERT_EQ(a.setField(tree.findByName("One")->id(), "duration", std::to_string(1.0 + round)), "");
    ASSERT_EQ(b.setField(tree.findByName("One")->id(), "duration", std::to_string(50.0 + round)), "");
    ASSERT_EQ(b.setField(tree.findByName("Two")->id(), "notes", "\"round " + std::to_string(round) + "\""), "");
    ASSERT_EQ(a.setRootField(sync::RootField::ConcurrencyEnabled, round % 2 ? "true" : "false"), "");
    if (round % 3 == 0) {
      // Straight to the executor (services are not relayed), as the operator holding the lease.
      std::string message;
      ASSERT_TRUE(a.add(tree.root()->id(), -1,
                        R"({"type": "Wait", "name": "Added )" + std::to_string(round) + R"(", "duration": 0.1})", "",
                        message))
          << message;
    }
  }
  ros::WallTime last_edit = ros::WallTime::now();
  ASSERT_TRUE(spinUntil(converged, 2.0)) << "not converged 2 s after the last edit";
  double seconds = (ros::WallTime::now() - last_edit).toSec();
  RecordProperty("converged_seconds", std::to_string(seconds));
}
