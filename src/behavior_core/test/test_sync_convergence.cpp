// Two operator replicas and a real executor over real ROS: concurrent writes of one field converge
// on the rule, structural edits from both converge, a late joiner gets the whole tree quickly, and
// bad input is refused with a reason while the robot's tree stays as it was.
#include <gtest/gtest.h>

#include <behavior_core/definition_fields.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>
#include <behavior_msgs/OperatorEdits.h>

#include "ros_test_support.h"
#include "tree_fingerprint.h"

using namespace behavior_core;
using namespace behavior_core::test_support;

namespace {

const char* kBehavior = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Wait", "name": "First", "duration": 0.2},
  {"type": "Sequence", "name": "Group", "children": [
    {"type": "Wait", "name": "Second", "duration": 0.2},
    {"type": "Checkpoint", "name": "Mark"}]},
  {"type": "Goto", "name": "Back", "target": "First"},
  {"type": "Wait", "name": "Last", "duration": 0.2}]})";

class SyncConvergence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry = new PluginNodeTypeRegistry();
    behaviors = new TestBehaviors(kBehavior);
    executor = startExecutor("sync_executor", *behaviors).release();
  }
  static void TearDownTestSuite() {
    delete executor;
    delete behaviors;
  }
  void SetUp() override {
    a = std::make_unique<OperatorReplica>(handle, "/sync_executor", *registry);
    b = std::make_unique<OperatorReplica>(handle, "/sync_executor", *registry);
    ASSERT_TRUE(a->waitForSync(20.0)) << "no tree from the executor";
    ASSERT_TRUE(b->waitForSync(5.0));
  }
  NodeId id(const std::string& name) { return a->replica().tree().findByName(name)->id(); }
  bool converged(std::initializer_list<OperatorReplica*> replicas) {
    std::string first;
    for (OperatorReplica* replica : replicas) {
      if (!replica->replica().synchronized() || replica->replica().pendingWrites() > 0) return false;
      std::string print = fingerprint(replica->replica().tree());
      if (first.empty()) first = print;
      if (print != first) return false;
    }
    return true;
  }

  static PluginNodeTypeRegistry* registry;
  static TestBehaviors* behaviors;
  static ChildProcess* executor;
  ros::NodeHandle handle;
  std::unique_ptr<OperatorReplica> a, b;
};

PluginNodeTypeRegistry* SyncConvergence::registry = nullptr;
TestBehaviors* SyncConvergence::behaviors = nullptr;
ChildProcess* SyncConvergence::executor = nullptr;

}  // namespace

TEST_F(SyncConvergence, SameInstantWritesOfOneFieldEndEqualEverywhere) {
  for (int round = 0; round < 15; ++round) {
    // Both replicas hold the same record, so both writes carry the same modification number.
    ASSERT_EQ(a->setField(id("First"), "duration", std::to_string(1.0 + round)), "");
    ASSERT_EQ(b->setField(id("First"), "duration", std::to_string(100.0 + round)), "");
    ASSERT_TRUE(spinUntil([&] { return converged({a.get(), b.get()}); }, 3.0)) << "round " << round;
  }
  // A third replica, started now, sees the robot's own value: the same one.
  OperatorReplica observer(handle, "/sync_executor", *registry);
  ASSERT_TRUE(observer.waitForSync(5.0));
  ASSERT_TRUE(spinUntil([&] { return converged({a.get(), b.get(), &observer}); }, 3.0));
  double value = static_cast<const BoundField<double>*>(
                     observer.replica().tree().findByName("First")->definition().fields().find("duration"))
                     ->value();
  // The winner of the last round is one of its two writes, the same everywhere.
  EXPECT_TRUE(value == 15.0 || value == 114.0) << value;
}

TEST_F(SyncConvergence, RootFieldRacesConverge) {
  for (int round = 0; round < 10; ++round) {
    ASSERT_EQ(a->setRootField(sync::RootField::NextExecutionIndex, std::to_string(round % 4)), "");
    ASSERT_EQ(b->setRootField(sync::RootField::NextExecutionIndex, std::to_string(3 - round % 4)), "");
    ASSERT_TRUE(spinUntil(
        [&] {
          return converged({a.get(), b.get()}) &&
                 a->replica().tree().controls().nextExecutionIndex == b->replica().tree().controls().nextExecutionIndex;
        },
        3.0))
        << "round " << round;
  }
}

TEST_F(SyncConvergence, StructuralEditsFromBothOperatorsConverge) {
  std::string message;
  NodeId added = 0;
  ASSERT_TRUE(a->add(id("Group"), 0, R"({"type": "Wait", "name": "Added", "duration": 0.1})", "", message, &added))
      << message;
  ASSERT_TRUE(b->move(id("Last"), id("Group"), 1, message)) << message;  // move into another parent
  ASSERT_TRUE(spinUntil([&] { return converged({a.get(), b.get()}) && b->replica().tree().find(added); }, 3.0));
  ASSERT_TRUE(a->move(id("Mark"), id("Group"), 0, message)) << message;  // reorder
  ASSERT_TRUE(b->remove(added, message)) << message;
  ASSERT_TRUE(spinUntil([&] { return converged({a.get(), b.get()}) && !a->replica().tree().find(added); }, 3.0));
  EXPECT_EQ(a->replica().tree().findByName("Group")->children()[0]->definition().name, "Mark");
  EXPECT_EQ(b->replica().tree().findByName("Last")->parent()->definition().name, "Group");
  // Put things back for the other tests.
  ASSERT_TRUE(a->move(id("Last"), id("Root"), -1, message)) << message;
  ASSERT_TRUE(a->move(id("Mark"), id("Group"), -1, message)) << message;
}

TEST_F(SyncConvergence, ALateJoinerHasTheWholeTreeWithinHalfASecond) {
  ros::WallTime start = ros::WallTime::now();
  OperatorReplica late(handle, "/sync_executor", *registry);
  ASSERT_TRUE(spinUntil([&] { return late.replica().synchronized(); }, 2.0));
  double seconds = (ros::WallTime::now() - start).toSec();
  EXPECT_LT(seconds, 0.5);
  EXPECT_EQ(fingerprint(late.replica().tree()), fingerprint(a->replica().tree()));
  RecordProperty("late_join_seconds", std::to_string(seconds));
}

TEST_F(SyncConvergence, BadServiceRequestsAreRefusedWithTheirReason) {
  std::string before = fingerprint(a->replica().tree());
  std::string message;
  EXPECT_FALSE(a->add(id("Root"), 0, R"({"type": "Teleport", "name": "X"})", "", message));
  EXPECT_NE(message.find("unknown node type 'Teleport'"), std::string::npos) << message;
  EXPECT_FALSE(a->add(id("First"), 0, R"({"type": "Wait", "name": "X", "duration": 1})", "", message));
  EXPECT_NE(message.find("is a leaf and cannot have children"), std::string::npos) << message;
  EXPECT_FALSE(a->add(id("Root"), 42, R"({"type": "Wait", "name": "X", "duration": 1})", "", message));
  EXPECT_NE(message.find("index 42 is out of range"), std::string::npos) << message;
  EXPECT_FALSE(a->add(9999, 0, R"({"type": "Wait", "name": "X", "duration": 1})", "", message));
  EXPECT_EQ(message, "no node with id 9999");
  EXPECT_FALSE(a->add(id("Root"), 0, "{\"type\": ", "", message));
  EXPECT_NE(message.find("definition:1:"), std::string::npos) << message;
  EXPECT_FALSE(a->move(id("Group"), id("Group"), 0, message));
  EXPECT_NE(message.find("would make a cycle"), std::string::npos) << message;
  EXPECT_FALSE(a->remove(id("First"), message));  // the goto targets it
  EXPECT_NE(message.find("no node named 'First'"), std::string::npos) << message;
  EXPECT_FALSE(a->load("../../../etc/passwd", message));
  EXPECT_NE(message.find("outside the behaviors root"), std::string::npos) << message;
  EXPECT_FALSE(a->load("Missing.json", message));
  EXPECT_NE(message.find("cannot read the file"), std::string::npos) << message;
  std::vector<std::string> problems;
  EXPECT_FALSE(a->validate(R"({"type": "Goto", "name": "G", "target": "Nowhere"})", "", problems, message));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("no node named 'Nowhere'"), std::string::npos);

  spinUntil([] { return false; }, 0.2);
  EXPECT_EQ(fingerprint(a->replica().tree()), before);
}

TEST_F(SyncConvergence, BadFieldWritesAreRefusedWithTheirReason) {
  std::string before = fingerprint(a->replica().tree());
  EXPECT_EQ(a->setField(id("First"), "isExecuting", "true"),
            "field 'isExecuting' is robot-owned status and cannot be written");
  EXPECT_EQ(a->setField(id("First"), "duration", "\"soon\""),
            "field 'duration': expected a number, got string \"soon\"");

  // Raw messages the replica would never send: the robot checks them itself.
  ros::Publisher raw = handle.advertise<behavior_msgs::OperatorEdits>("/sync_executor/operator_edits", 10);
  std::vector<behavior_msgs::EditRefusal> refusals;
  ros::Subscriber listen = handle.subscribe<behavior_msgs::EditRefusal>(
      "/sync_executor/edit_refusals", 20, [&](const behavior_msgs::EditRefusal::ConstPtr& r) {
        if (r->sender_id == 77) refusals.push_back(*r);
      });
  ASSERT_TRUE(spinUntil([&] { return raw.getNumSubscribers() > 0 && listen.getNumPublishers() > 0; }, 5.0));
  behavior_msgs::OperatorEdits edits;
  edits.sender_id = 77;
  std::string granted;
  ASSERT_TRUE(a->requestAuthority(granted)) << granted;
  edits.operator_id = a->operatorId();  // the lease holder's name: the robot checks the writes themselves
  edits.sequence = 1;
  auto write = [](std::uint32_t node, const std::string& field, const std::string& value) {
    behavior_msgs::FieldWrite w;
    w.node_id = node;
    w.field = field;
    w.value_json = value;
    w.record.writer_id = 77;
    w.record.number = 1000;
    w.record.stamp = ros::Time::now();
    return w;
  };
  edits.writes = {write(12345, "duration", "1.0"), write(id("First"), "hasFailed", "true"),
                  write(id("First"), "duration", "[1, 2]"), write(id("Back"), "target", "\"Nowhere\"")};
  raw.publish(edits);
  ASSERT_TRUE(spinUntil([&] { return refusals.size() >= 4; }, 3.0));
  EXPECT_EQ(refusals[0].reason, "no node with id 12345");
  EXPECT_EQ(refusals[1].reason, "field 'hasFailed' is robot-owned status and cannot be written");
  EXPECT_EQ(refusals[2].reason, "field 'duration': expected a number, got array [1,2]");
  EXPECT_NE(refusals[3].reason.find("dangling reference"), std::string::npos) << refusals[3].reason;

  OperatorReplica observer(handle, "/sync_executor", *registry);
  ASSERT_TRUE(observer.waitForSync(5.0));
  EXPECT_EQ(fingerprint(observer.replica().tree()), before);
}
