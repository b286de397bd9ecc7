// The executor's ~mirror_node service: a subtree is mirrored in the running tree, operators see
// the mirrored values, and a mirror that would break a reference from outside is refused whole.
#include <gtest/gtest.h>

#include <behavior_msgs/MirrorNode.h>

#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>

#include "ros_test_support.h"

using namespace behavior_core;
using namespace behavior_core::test_support;

namespace {

const char* kBehavior = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Sequence", "name": "Right side", "children": [
    {"type": "Wait", "name": "Reach right", "duration": 0.5},
    {"type": "Wait", "name": "Pull right", "executeAfter": "Reach right", "duration": 0.5}]},
  {"type": "Sequence", "name": "Left side", "children": [
    {"type": "Wait", "name": "Reach left again", "duration": 0.5}]},
  {"type": "Goto", "name": "Again", "target": "Reach left again"}]})";

struct MirrorAnswer {
  bool success = false;
  std::string message;
};

// Through the operator's replica: it holds the authority lease the robot asks of every edit.
MirrorAnswer mirror(OperatorReplica& replica, NodeId id) {
  MirrorAnswer answer;
  answer.success = replica.mirror(id, answer.message);
  return answer;
}

}  // namespace

TEST(MirrorNode, MirrorsASubtreeAndOperatorsSeeIt) {
  PluginNodeTypeRegistry registry;
  TestBehaviors behaviors(kBehavior);
  auto executor = startExecutor("mirror_executor", behaviors);
  ros::NodeHandle handle;
  OperatorReplica replica(handle, "/mirror_executor", registry);
  ASSERT_TRUE(replica.waitForSync(20.0));
  auto& tree = replica.replica().tree();

  auto response = mirror(replica, tree.findByName("Right side")->id());
  ASSERT_TRUE(response.success) << response.message;
  ASSERT_TRUE(spinUntil([&] { return tree.findByName("Pull left") != nullptr; }, 5.0));
  EXPECT_NE(tree.findByName("Left side"), nullptr);
  EXPECT_NE(tree.findByName("Reach left"), nullptr);
  EXPECT_EQ(tree.findByName("Right side"), nullptr);
  EXPECT_EQ(tree.findByName("Pull left")->definition().executeAfter, "Reach left");
  // The Left side subtree was not part of the mirror.
  EXPECT_NE(tree.findByName("Reach left again"), nullptr);
}

TEST(MirrorNode, ARefusedMirrorNamesTheDanglingReferenceAndChangesNothing) {
  PluginNodeTypeRegistry registry;
  TestBehaviors behaviors(kBehavior);
  auto executor = startExecutor("mirror_refusal_executor", behaviors);
  ros::NodeHandle handle;
  OperatorReplica replica(handle, "/mirror_refusal_executor", registry);
  ASSERT_TRUE(replica.waitForSync(20.0));
  auto& tree = replica.replica().tree();

  // Goto "Again" names "Reach left again" from outside the mirrored subtree.
  auto response = mirror(replica, tree.findByName("Left side")->id());
  EXPECT_FALSE(response.success);
  EXPECT_NE(response.message.find("dangling reference"), std::string::npos) << response.message;
  EXPECT_NE(response.message.find("Reach left again"), std::string::npos) << response.message;
  // A later write still lands on the unchanged names.
  ASSERT_EQ(replica.setField(tree.findByName("Reach left again")->id(), "duration", "0.75"), "");
  ASSERT_TRUE(replica.waitForApplied(3.0).empty());
  EXPECT_NE(tree.findByName("Left side"), nullptr);
  EXPECT_NE(tree.findByName("Reach right"), nullptr);

  auto missing = mirror(replica, 9999);
  EXPECT_FALSE(missing.success);
  EXPECT_NE(missing.message.find("9999"), std::string::npos);
}
