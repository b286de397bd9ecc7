// The executor's authority lease on a real master: only the holder's edits, field writes, loads and
// saves land; a stray client is refused with the holder's name and changes nothing, on the robot or
// on disk; a take-over needs a reason; a silent holder loses the lease; the CLI shows and asks for it.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <behavior_msgs/AuthorityState.h>
#include <behavior_msgs/EditRefusal.h>
#include <behavior_msgs/OperatorEdits.h>

#include <behavior_core/definition_fields.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>

#include "ros_test_support.h"
#include "tree_fingerprint.h"

using namespace behavior_core;
using namespace behavior_core::test_support;

namespace {

const char* kBehavior = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Wait", "name": "One", "duration": 0.5},
  {"type": "Sequence", "name": "Group", "children": [
    {"type": "Wait", "name": "Two", "duration": 0.5}]}]})";
const char* kExecutor = "/authority_executor";

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Runs behavior_cli as `operator_id` and returns its exit status, stdout and stderr together in output.
int cli(const std::string& operator_id, const std::string& command, std::string& output) {
  return runCommand("rosrun behavior_core behavior_cli --executor " + std::string(kExecutor) + " --operator " +
                        operator_id + " " + command,
                    output);
}

class AuthorityLease : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    behaviors = new TestBehaviors(kBehavior);
    executor = startExecutor("authority_executor", *behaviors).release();
  }
  static void TearDownTestSuite() {
    delete executor;
    delete behaviors;
  }
  void SetUp() override {
    alice = std::make_unique<OperatorReplica>(handle, kExecutor, registry, "alice");
    ASSERT_TRUE(alice->waitForSync(20.0)) << "no tree from the executor";
    std::string message;
    // A previous test may have left bob holding it: alice takes it back, as an operator would.
    ASSERT_TRUE(alice->takeOverAuthority("test setup", message)) << message;
  }
  NodeId id(const std::string& name) { return alice->replica().tree().findByName(name)->id(); }
  // The robot's tree as a replica that only watches sees it.
  std::string robotTree() {
    OperatorReplica observer(handle, kExecutor, registry, "observer");
    EXPECT_TRUE(observer.waitForSync(5.0));
    return fingerprint(observer.replica().tree());
  }

  static TestBehaviors* behaviors;
  static ChildProcess* executor;
  ros::NodeHandle handle;
  PluginNodeTypeRegistry registry;
  std::unique_ptr<OperatorReplica> alice;
};
TestBehaviors* AuthorityLease::behaviors = nullptr;
ChildProcess* AuthorityLease::executor = nullptr;

}  // namespace

TEST_F(AuthorityLease, TheHoldersEditsLandAndAStrayClientsAreRefusedWithTheHoldersName) {
  ASSERT_EQ(alice->setField(id("One"), "duration", "0.75"), "");
  ASSERT_TRUE(alice->waitForApplied(3.0).empty());
  EXPECT_EQ(alice->authorityState().holder, "alice");
  EXPECT_TRUE(alice->holdsAuthority());
  const std::string before = robotTree();
  const std::string file = behaviors->path() + "/Test.json";
  const std::string file_before = fileText(file);

  OperatorReplica bob(handle, kExecutor, registry, "bob");
  ASSERT_TRUE(bob.waitForSync(5.0));
  ASSERT_EQ(bob.setField(id("One"), "duration", "9.0"), "");
  ASSERT_EQ(bob.setRootField(sync::RootField::AutomaticExecution, "true"), "");
  auto refused = bob.waitForApplied(3.0);
  ASSERT_FALSE(refused.empty());
  EXPECT_TRUE(contains(refused[0], "held by 'alice'")) << refused[0];
  std::string message;
  EXPECT_FALSE(bob.add(id("Root"), -1, R"({"type": "Wait", "name": "Stray", "duration": 1})", "", message));
  EXPECT_TRUE(contains(message, "held by 'alice'")) << message;
  EXPECT_FALSE(bob.remove(id("Two"), message));
  EXPECT_FALSE(bob.move(id("Two"), id("Root"), 0, message));
  EXPECT_FALSE(bob.mirror(id("Group"), message));
  EXPECT_FALSE(bob.load("Test.json", message));
  EXPECT_FALSE(bob.save(0, message));
  EXPECT_TRUE(contains(message, "held by 'alice'")) << message;
  // Bob's replica takes the robot's values back; the robot and the file are as alice left them.
  ASSERT_TRUE(spinUntil(
      [&] { return bob.replica().pendingWrites() == 0 && fingerprint(bob.replica().tree()) == before; }, 3.0));
  EXPECT_EQ(robotTree(), before);
  EXPECT_FALSE(contains(before, "Stray"));
  EXPECT_EQ(fileText(file), file_before);

  // Someone not on the allowlist cannot even ask, nor take over.
  OperatorReplica mallory(handle, kExecutor, registry, "mallory");
  EXPECT_FALSE(mallory.requestAuthority(message));
  EXPECT_TRUE(contains(message, "not on this robot's allowlist")) << message;
  EXPECT_FALSE(mallory.takeOverAuthority("I insist", message));
  EXPECT_EQ(alice->authorityState().holder, "alice");

  // A raw message without an operator id, from a process that is no replica at all.
  ros::Publisher raw = handle.advertise<behavior_msgs::OperatorEdits>(std::string(kExecutor) + "/operator_edits", 5);
  std::vector<std::string> reasons;
  ros::Subscriber listen = handle.subscribe<behavior_msgs::EditRefusal>(
      std::string(kExecutor) + "/edit_refusals", 10, [&](const behavior_msgs::EditRefusal::ConstPtr& refusal) {
        if (refusal->sender_id == 4242) reasons.push_back(refusal->reason);
      });
  ASSERT_TRUE(spinUntil([&] { return raw.getNumSubscribers() > 0 && listen.getNumPublishers() > 0; }, 5.0));
  behavior_msgs::OperatorEdits edits;
  edits.sender_id = 4242;
  edits.sequence = 1;
  behavior_msgs::FieldWrite write;
  write.node_id = id("One");
  write.field = "duration";
  write.value_json = "5.0";
  write.record.writer_id = 4242;
  write.record.number = 1000;
  write.record.stamp = ros::Time::now();
  edits.writes.push_back(write);
  raw.publish(edits);
  ASSERT_TRUE(spinUntil([&] { return !reasons.empty(); }, 3.0));
  EXPECT_TRUE(contains(reasons[0], "no operator id")) << reasons[0];
  EXPECT_EQ(robotTree(), before);
}

TEST_F(AuthorityLease, ATakeOverNeedsAReasonAndTheFormerHolderIsThenRefused) {
  OperatorReplica bob(handle, kExecutor, registry, "bob");
  ASSERT_TRUE(bob.waitForSync(5.0));
  std::string message;
  EXPECT_FALSE(bob.requestAuthority(message));
  EXPECT_TRUE(contains(message, "held by 'alice'")) << message;
  EXPECT_FALSE(bob.takeOverAuthority("   ", message));
  EXPECT_TRUE(contains(message, "needs a reason")) << message;
  ASSERT_TRUE(bob.takeOverAuthority("alice's laptop froze", message)) << message;
  EXPECT_TRUE(bob.holdsAuthority());
  // Alice hears it on ~authority_state, and her next edit is refused with bob's name.
  ASSERT_TRUE(spinUntil([&] { return alice->authorityState().holder == "bob"; }, 3.0));
  EXPECT_TRUE(contains(alice->authorityState().last_event, "alice's laptop froze"));
  EXPECT_FALSE(alice->holdsAuthority());
  ASSERT_EQ(alice->setField(id("Two"), "duration", "2.5"), "");
  auto refused = alice->waitForApplied(3.0);
  ASSERT_FALSE(refused.empty());
  EXPECT_TRUE(contains(refused[0], "held by 'bob'")) << refused[0];
  ASSERT_EQ(bob.setField(id("Two"), "duration", "1.25"), "");
  EXPECT_TRUE(bob.waitForApplied(3.0).empty());
  EXPECT_TRUE(contains(fieldsToJson(bob.replica().tree().findByName("Two")->definition()), "1.25"));
}

TEST_F(AuthorityLease, ASilentHolderLosesTheLeaseAndARunningOneKeepsIt) {
  std::string message;
  {
    OperatorReplica bob(handle, kExecutor, registry, "bob");
    ASSERT_TRUE(bob.takeOverAuthority("bob's turn", message)) << message;
    // Bob's replica renews while it runs: past the 3 s lease, he still holds it.
    spinUntil([] { return false; }, 4.0);
    EXPECT_TRUE(bob.holdsAuthority());
    EXPECT_FALSE(alice->requestAuthority(message));
  }
  // Bob's process is gone: within the lease (3 s) and a state period, the lease is free again.
  ASSERT_TRUE(spinUntil([&] { return alice->authorityState().holder.empty(); }, 6.0))
      << "holder " << alice->authorityState().holder;
  EXPECT_TRUE(contains(alice->authorityState().last_event, "expired")) << alice->authorityState().last_event;
  ASSERT_TRUE(alice->requestAuthority(message)) << message;
}

TEST_F(AuthorityLease, TheCliShowsTheHolderAndIsRefusedWhileAnotherHoldsIt) {
  std::string output;
  // Alice's replica renews her 3 s lease from its timer, but each CLI call blocks this thread for a
  // second or more (several on a loaded machine: CI saw her lease lapse and bob's load land), so her
  // callbacks run on a thread of their own while the CLI runs.
  ros::AsyncSpinner alice_renews(1);
  alice_renews.start();
  ASSERT_EQ(cli("bob", "authority status", output), 0) << output;
  EXPECT_TRUE(contains(output, "\"holder\": \"alice\"")) << output;
  EXPECT_EQ(cli("bob", "set One duration 4.0", output), 1) << output;
  EXPECT_TRUE(contains(output, "held by 'alice'")) << output;
  EXPECT_EQ(cli("bob", "load Test.json", output), 1) << output;
  EXPECT_TRUE(contains(output, "held by 'alice'")) << output;
  EXPECT_EQ(cli("bob", "authority take-over", output), 1) << output;
  ASSERT_EQ(cli("bob", "authority take-over alice went home", output), 0) << output;
  // The CLI holds the lease across its invocations (the same operator id), until it lapses.
  ASSERT_EQ(cli("bob", "set One duration 4.0", output), 0) << output;
  ASSERT_EQ(cli("bob", "authority release", output), 0) << output;
  alice_renews.stop();
  ASSERT_TRUE(spinUntil([&] { return alice->authorityState().holder.empty(); }, 3.0));
}
