// Robot and operator replicas wired in-process, with and without message loss: CRDT merges, acks,
// late joins, topology changes, executor restarts and bad messages.
#include <gtest/gtest.h>

#include <random>

#include <behavior_core/behavior_files.h>
#include <behavior_core/definition_fields.h>
#include <behavior_core/sync/clock_offset_estimator.h>
#include <behavior_core/sync/replica_tree.h>
#include <behavior_core/sync/robot_tree_sync.h>
#include <behavior_core/tree_editor.h>

#include "temp_behaviors_root.h"
#include "tree_fingerprint.h"
#include "test_node_types.h"

using namespace behavior_core;
using namespace behavior_core::sync;
using behavior_core::test_support::fingerprint;

namespace {

const char* kTree = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Reach", "name": "A", "x": 0.1, "yawDeg": 0.0, "trajectoryDuration": 1.0, "side": "left"},
  {"type": "Fallback", "name": "F", "children": [
    {"type": "Reach", "name": "B", "x": 0.2, "yawDeg": 0.0, "trajectoryDuration": 1.0, "side": "left"},
    {"type": "Jump", "name": "Again", "target": "A"}]},
  {"type": "Reach", "name": "C", "x": 0.3, "yawDeg": 0.0, "trajectoryDuration": 1.0, "side": "right"}]})";

class SyncMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    test_support::registerTestTypes(registry);
    files = std::make_unique<BehaviorFiles>(root.path(), registry);
    LoadResult loaded = files->parse(kTree, "inline");
    ASSERT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
    tree.reset(loaded.root);
    robot = std::make_unique<RobotTreeSync>(tree, 1, 1001);
    robot->topologyChanged(now);
  }

  // One sync period: the robot publishes, replicas merge and answer. drop: chance to lose each message.
  void pump(int periods = 1, double drop = 0.0) {
    std::bernoulli_distribution lost(drop);
    for (int i = 0; i < periods; ++i) {
      now += 1.0 / 30.0;
      behavior_msgs::TreeSnapshot snapshot;
      robot->buildSnapshot(snapshot, now, "inline.json");
      for (ReplicaTree* replica : {&a, &b}) {
        if (!lost(random)) replica->applySnapshot(snapshot, 0.0);
        behavior_msgs::OperatorEdits edits;
        if (replica->takeEdits(edits) && !lost(random)) {
          for (const auto& refusal : robot->applyEdits(edits, 0.0, now)) refusals.push_back(refusal.reason);
        }
      }
    }
  }
  bool converged() {
    std::string robot_view = fingerprint(tree);
    return a.synchronized() && b.synchronized() && a.pendingWrites() == 0 && b.pendingWrites() == 0 &&
           fingerprint(a.tree()) == robot_view && fingerprint(b.tree()) == robot_view;
  }
  NodeId idOf(const std::string& name) { return tree.findByName(name)->id(); }
  double xOf(const BehaviorTree& t, const std::string& name) {
    return static_cast<const test_support::TestReach&>(t.findByName(name)->definition()).x;
  }

  StaticNodeTypeRegistry registry;
  test_support::TempBehaviorsRoot root;
  std::unique_ptr<BehaviorFiles> files;
  BehaviorTree tree;
  std::unique_ptr<RobotTreeSync> robot;
  ReplicaTree a{registry, 100};
  ReplicaTree b{registry, 200};
  std::vector<std::string> refusals;
  std::mt19937 random{42};
  double now = 10.0;
};

}  // namespace

TEST_F(SyncMerge, ALateJoinerGetsTheWholeTreeWithTheRobotsIds) {
  pump(3);
  ASSERT_TRUE(a.synchronized());
  EXPECT_EQ(fingerprint(a.tree()), fingerprint(tree));
  EXPECT_EQ(a.tree().findByName("B")->id(), idOf("B"));
  EXPECT_EQ(a.behaviorFile(), "inline.json");
}

TEST_F(SyncMerge, IdleSnapshotsCarryNoFullPayloads) {
  pump(3);
  behavior_msgs::TreeSnapshot snapshot;
  robot->buildSnapshot(snapshot, now += 0.033, "inline.json");
  EXPECT_TRUE(snapshot.full_payloads.empty());
  EXPECT_EQ(snapshot.ids.size(), tree.nodes().size());
}

TEST_F(SyncMerge, ALocalEditAppliesAtOnceAndReachesEveryone) {
  pump(3);
  ASSERT_EQ(a.writeField(idOf("C"), "x", "0.75", now), "");
  EXPECT_DOUBLE_EQ(xOf(a.tree(), "C"), 0.75);  // at once, before the robot has it
  pump(2);
  EXPECT_TRUE(converged());
  EXPECT_DOUBLE_EQ(xOf(tree, "C"), 0.75);
  EXPECT_DOUBLE_EQ(xOf(b.tree(), "C"), 0.75);
  EXPECT_TRUE(refusals.empty());
}

TEST_F(SyncMerge, AnUnauthorizedWriteIsRefusedOnceAndTheWriterTakesTheRobotsValue) {
  pump(3);
  ASSERT_EQ(a.writeField(idOf("C"), "x", "0.75", now), "");
  behavior_msgs::OperatorEdits edits;
  ASSERT_TRUE(a.takeEdits(edits));
  auto refused = robot->applyEdits(edits, 0.0, now, "the authority lease is held by 'bob'");
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].reason, "the authority lease is held by 'bob'");
  EXPECT_TRUE(robot->applyEdits(edits, 0.0, now, "held").empty());  // a resend is not refused twice
  pump(3);
  EXPECT_TRUE(converged());
  EXPECT_DOUBLE_EQ(xOf(tree, "C"), 0.3);
  EXPECT_DOUBLE_EQ(xOf(a.tree(), "C"), 0.3);
  // Its next write carries the refused one's number again (it took the robot's record back), later: it lands.
  ASSERT_EQ(a.writeField(idOf("C"), "x", "0.6", now + 0.01), "");
  pump(3);
  EXPECT_TRUE(converged());
  EXPECT_DOUBLE_EQ(xOf(tree, "C"), 0.6);
  EXPECT_TRUE(refusals.empty());
  // Only the write that landed is the robot's to log, with its values before and after.
  auto applied = robot->takeAppliedWrites();
  ASSERT_EQ(applied.size(), 1u);
  EXPECT_EQ(applied[0].node_name, "C");
  EXPECT_EQ(applied[0].field, "x");
  EXPECT_EQ(applied[0].before, "0.3");
  EXPECT_EQ(applied[0].after, "0.6");
  EXPECT_TRUE(robot->takeAppliedWrites().empty());
}

TEST_F(SyncMerge, SameInstantWritesConvergeOnTheRule) {
  pump(3);
  for (int round = 0; round < 50; ++round) {
    double instant = now;
    ASSERT_EQ(a.writeField(idOf("A"), "x", std::to_string(0.001 * round), instant), "");
    ASSERT_EQ(b.writeField(idOf("A"), "x", std::to_string(0.5 + 0.001 * round), instant), "");
    pump(3);
    ASSERT_TRUE(converged()) << "round " << round;
    // Equal numbers and equal stamps: the higher writer id (b) wins, everywhere.
    EXPECT_NEAR(xOf(tree, "A"), 0.5 + 0.001 * round, 1e-9) << "round " << round;
  }
}

TEST_F(SyncMerge, TheLoserOfARaceTakesTheWinnersValue) {
  // b's write reaches the robot first and wins; a's, with the same number and an earlier stamp,
  // arrives later and is refused. a must end with b's value, not its own.
  pump(3);
  ASSERT_EQ(a.writeField(idOf("A"), "x", "0.3", now - 0.01), "");
  ASSERT_EQ(b.writeField(idOf("A"), "x", "0.8", now), "");
  behavior_msgs::OperatorEdits from_b, from_a;
  ASSERT_TRUE(b.takeEdits(from_b));
  EXPECT_TRUE(robot->applyEdits(from_b, 0.0, now).empty());
  behavior_msgs::TreeSnapshot snapshot;
  robot->buildSnapshot(snapshot, now += 0.033, "inline.json");
  a.applySnapshot(snapshot, 0.0);  // carries b's value while a's write is still pending
  EXPECT_DOUBLE_EQ(xOf(a.tree(), "A"), 0.3);
  ASSERT_TRUE(a.takeEdits(from_a));
  EXPECT_EQ(robot->applyEdits(from_a, 0.0, now).size(), 1u);
  pump(3);
  EXPECT_TRUE(converged());
  EXPECT_DOUBLE_EQ(xOf(a.tree(), "A"), 0.8);
}

TEST_F(SyncMerge, TheLaterOfTwoRacingWritesWins) {
  pump(3);
  ASSERT_EQ(b.writeField(idOf("A"), "x", "0.9", now), "");
  ASSERT_EQ(a.writeField(idOf("A"), "x", "0.4", now + 0.01), "");  // same number, later stamp
  pump(3);
  ASSERT_TRUE(converged());
  EXPECT_DOUBLE_EQ(xOf(tree, "A"), 0.4);
  EXPECT_DOUBLE_EQ(xOf(b.tree(), "A"), 0.4);
}

TEST_F(SyncMerge, RootFieldsMergeAndTheRobotsOwnChangesCount) {
  pump(3);
  ASSERT_EQ(a.writeRootField(RootField::NextExecutionIndex, "2", now), "");
  pump(2);
  EXPECT_EQ(tree.controls().nextExecutionIndex, 2);
  EXPECT_EQ(b.tree().controls().nextExecutionIndex, 2);
  tree.controls().nextExecutionIndex = 3;  // the executor advances
  pump(2);
  EXPECT_EQ(a.tree().controls().nextExecutionIndex, 3);
  EXPECT_TRUE(converged());
}

TEST_F(SyncMerge, ThirtyPercentLossStillConverges) {
  pump(3);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  for (int round = 0; round < 20; ++round) {
    a.writeField(idOf("A"), "x", std::to_string(value(random)), now);
    b.writeField(idOf("C"), "x", std::to_string(value(random)), now);
    b.writeField(idOf("A"), "x", std::to_string(value(random)), now);
    a.writeRootField(RootField::ConcurrencyEnabled, round % 2 ? "true" : "false", now);
    pump(1, 0.3);
  }
  int periods = 0;
  while (!converged() && periods < 60) {  // 2 s at 30 Hz
    pump(1, 0.3);
    ++periods;
  }
  EXPECT_TRUE(converged()) << "not converged after 2 s of 30% loss";
}

TEST_F(SyncMerge, TopologyChangesArriveAllAtOnceWithStableIds) {
  pump(3);
  NodeId b_id = idOf("B");
  TreeEditor editor(tree, *files);
  EditResult added = editor.add(
      idOf("Root"), 1,
      R"({"type": "Reach", "name": "New", "x": 0.5, "yawDeg": 0.0, "trajectoryDuration": 1.0, "side": "left"})", "");
  ASSERT_TRUE(added.ok) << added.message;
  ASSERT_TRUE(editor.move(idOf("C"), idOf("F"), 0).ok);
  robot->topologyChanged(now);
  pump(3);
  EXPECT_TRUE(converged());
  EXPECT_EQ(a.tree().findByName("B")->id(), b_id);
  EXPECT_EQ(a.tree().findByName("New")->id(), added.node_id);
  EXPECT_EQ(a.tree().findByName("C")->parent()->definition().name, "F");

  ASSERT_TRUE(editor.remove(idOf("New")).ok);
  robot->topologyChanged(now);
  pump(2);
  EXPECT_TRUE(converged());
  EXPECT_EQ(a.tree().findByName("New"), nullptr);
}

TEST_F(SyncMerge, AnExecutorRestartIsSeenAndResynchronized) {
  pump(3);
  ASSERT_EQ(a.writeField(idOf("A"), "x", "0.6", now), "");
  LoadResult reloaded = files->parse(kTree, "inline");
  tree.reset(reloaded.root);  // the restarted executor has the file's values and new ids
  robot = std::make_unique<RobotTreeSync>(tree, 1, 2002);
  robot->topologyChanged(now);
  pump(3);
  EXPECT_EQ(a.robotInstance(), 2002u);
  EXPECT_TRUE(converged());
  EXPECT_DOUBLE_EQ(xOf(a.tree(), "A"), 0.1);  // the old instance's edit is dropped with it
}

TEST_F(SyncMerge, BadWritesAreRefusedWithAReasonAndChangeNothing) {
  pump(3);
  auto write = [](std::uint32_t node, const std::string& field, const std::string& value, std::uint32_t number) {
    behavior_msgs::FieldWrite w;
    w.node_id = node;
    w.field = field;
    w.value_json = value;
    w.record.writer_id = 100;
    w.record.number = number;
    return w;
  };
  behavior_msgs::OperatorEdits edits;
  edits.sender_id = 100;
  edits.sequence = 1;
  edits.writes = {write(999, "x", "1.0", 5),
                  write(idOf("A"), "isExecuting", "true", 5),
                  write(idOf("A"), "x", "\"far\"", 5),
                  write(idOf("A"), "nope", "1", 5),
                  write(idOf("A"), "x", "{not json", 6),
                  write(0, "automaticExecution", "3", 5),
                  write(0, "bogus", "true", 5),
                  write(idOf("B"), "name", "\"Renamed\"", 5),
                  write(idOf("Again"), "target", "\"Missing\"", 5),
                  write(0, "nextExecutionIndex", "99", 5)};
  auto refused = robot->applyEdits(edits, 0.0, now);
  ASSERT_EQ(refused.size(), 9u);  // all but the rename of an unreferenced node
  EXPECT_EQ(refused[8].reason, "next execution index 99 is out of range 0..4");
  EXPECT_EQ(tree.controls().nextExecutionIndex, 0);
  EXPECT_EQ(refused[0].reason, "no node with id 999");
  EXPECT_EQ(refused[1].reason, "field 'isExecuting' is robot-owned status and cannot be written");
  EXPECT_EQ(refused[2].reason, "field 'x': expected a number, got string \"far\"");
  EXPECT_NE(refused[3].reason.find("has no field 'nope'"), std::string::npos);
  EXPECT_EQ(refused[4].reason, "'{not json' is not JSON");
  EXPECT_EQ(refused[5].reason, "automaticExecution expects true or false");
  EXPECT_EQ(refused[6].reason, "the root has no field 'bogus'");
  EXPECT_NE(refused[7].reason.find("dangling reference"), std::string::npos) << refused[7].reason;
  EXPECT_EQ(tree.findByName("Renamed")->id(), idOf("Renamed"));
  EXPECT_DOUBLE_EQ(xOf(tree, "A"), 0.1);
  EXPECT_TRUE(tree.controls().automaticExecution == false);
  EXPECT_EQ(static_cast<test_support::TestJump&>(tree.findByName("Again")->definition()).target, "A");

  // A stale write: another writer's lower modification number than what the robot holds.
  edits.writes = {write(idOf("C"), "x", "0.9", 7)};
  edits.sequence = 2;
  EXPECT_TRUE(robot->applyEdits(edits, 0.0, now).empty());
  behavior_msgs::OperatorEdits other;
  other.sender_id = 200;
  other.sequence = 1;
  other.writes = {write(idOf("C"), "x", "0.1", 3)};
  other.writes[0].record.writer_id = 200;
  auto stale = robot->applyEdits(other, 0.0, now);
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0].reason, "stale write: modification 3 is older than 7");
  EXPECT_DOUBLE_EQ(xOf(tree, "C"), 0.9);
  // Its resend, and a resend of the applied write, are dropped without a refusal.
  EXPECT_TRUE(robot->applyEdits(other, 0.0, now).empty());
  EXPECT_TRUE(robot->applyEdits(edits, 0.0, now).empty());

  // A write in someone else's name.
  edits.writes = {write(idOf("C"), "x", "0.2", 9)};
  edits.sender_id = 555;
  ASSERT_EQ(robot->applyEdits(edits, 0.0, now).size(), 1u);
  EXPECT_DOUBLE_EQ(xOf(tree, "C"), 0.9);
}

TEST_F(SyncMerge, TheReplicaRefusesWritesItCanCheckItself) {
  pump(3);
  EXPECT_EQ(a.writeField(idOf("A"), "hasFailed", "true", now),
            "field 'hasFailed' is robot-owned status and cannot be written");
  EXPECT_EQ(a.writeField(idOf("A"), "side", "\"up\"", now), "field 'side': 'up' is not one of: left, right");
  EXPECT_EQ(a.writeField(4242, "x", "1", now), "no node with id 4242");
  EXPECT_EQ(a.writeRootField(RootField::NextExecutionIndex, "-3", now), "next execution index -3 is out of range");
  EXPECT_EQ(a.pendingWrites(), 0u);
}

TEST_F(SyncMerge, MalformedSnapshotsLeaveTheReplicaAsItWas) {
  pump(3);
  std::string before = fingerprint(a.tree());
  behavior_msgs::TreeSnapshot snapshot;
  robot->buildSnapshot(snapshot, now += 0.033, "inline.json");
  snapshot.child_counts.pop_back();  // arrays of different lengths
  snapshot.ids.push_back(77);
  a.applySnapshot(snapshot, 0.0);
  EXPECT_EQ(fingerprint(a.tree()), before);

  robot->buildSnapshot(snapshot, now += 0.033, "inline.json");
  snapshot.child_counts[0] = 60000;  // a layout that runs past the end
  snapshot.ids.push_back(78);
  snapshot.child_counts.push_back(0);
  snapshot.status_bits.push_back(0);
  snapshot.definition_revisions.push_back(0);
  snapshot.definition_ids.push_back(0);
  a.applySnapshot(snapshot, 0.0);
  EXPECT_EQ(fingerprint(a.tree()), before);

  pump(2);  // and recovers with the next good one
  EXPECT_TRUE(a.synchronized());
}

TEST(ClockOffset, EstimatesFromTheShortestRoundTrip) {
  ClockOffsetEstimator estimator;
  EXPECT_FALSE(estimator.hasEstimate());
  // Peer clock is 2.0 s ahead; symmetric 10 ms delays, then one asymmetric slow sample.
  estimator.addRoundTrip(100.0, 102.010, 100.020);
  estimator.addRoundTrip(101.0, 103.090, 101.100);
  EXPECT_NEAR(estimator.offset(), 2.0, 1e-9);
  EXPECT_NEAR(estimator.bestRoundTrip(), 0.02, 1e-9);
  EXPECT_NEAR(estimator.toLocal(105.0), 103.0, 1e-9);
}

TEST(ModificationRecords, HigherNumberThenLaterStampThenWriterId) {
  EXPECT_TRUE(incomingWins({1, 5, 0.0}, {2, 4, 9.0}));
  EXPECT_FALSE(incomingWins({1, 4, 9.0}, {2, 5, 0.0}));
  EXPECT_TRUE(incomingWins({1, 5, 2.0}, {2, 5, 1.0}));
  EXPECT_FALSE(incomingWins({1, 5, 1.0}, {2, 5, 2.0}));
  EXPECT_TRUE(incomingWins({3, 5, 1.0}, {2, 5, 1.0}));
  EXPECT_FALSE(incomingWins({2, 5, 1.0}, {2, 5, 1.0}));
}

TEST_F(SyncMerge, ALayoutThatPutsANodeInsideItselfIsRefused) {
  // Found by the sync fuzzer: a repeated id made a definition its own child.
  pump(3);
  std::string before = fingerprint(a.tree());
  behavior_msgs::TreeSnapshot snapshot;
  robot->buildSnapshot(snapshot, now += 0.033, "inline.json");
  snapshot.ids = {snapshot.ids[0], snapshot.ids[0]};
  snapshot.child_counts = {1, 1};
  snapshot.status_bits = {0, 0};
  snapshot.definition_revisions = {0, 0};
  snapshot.definition_ids = {snapshot.definition_ids[0], snapshot.definition_ids[0]};
  a.applySnapshot(snapshot, 0.0);
  EXPECT_EQ(fingerprint(a.tree()), before);
  pump(2);
  EXPECT_TRUE(converged());
}
