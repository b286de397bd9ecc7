// libFuzzer target for synchronization messages: malformed snapshots fed to an operator replica and
// malformed edits fed to the robot, in the names of fuzzed operators while the authority lease is
// requested, taken over and released at random. Nothing may crash; the robot's tree must stay valid
// and unchanged by edits whose sender does not hold the lease; and after the garbage, a few real
// snapshots must bring the replica back to exactly the robot's tree.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <fuzzer/FuzzedDataProvider.h>

#include <behavior_core/behavior_files.h>
#include <behavior_core/definition_fields.h>
#include <behavior_core/node_type_registry.h>
#include <behavior_core/operator_authority.h>

#include "fuzz_types_registry.h"
#include <behavior_core/sync/replica_tree.h>
#include <behavior_core/sync/robot_tree_sync.h>
#include <behavior_core/tree_validation.h>

using namespace behavior_core;

namespace {

const char* kTree = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Wait", "name": "A", "duration": 0.5},
  {"type": "Fallback", "name": "F", "children": [{"type": "Wait", "name": "B", "duration": 1.0}, {"type": "Goto", "name": "G", "target": "A"}]},
  {"type": "Checkpoint", "name": "C"}]})";

const char* kFields[] = {"name",
                         "notes",
                         "executeAfter",
                         "duration",
                         "target",
                         "isExecuting",
                         "automaticExecution",
                         "nextExecutionIndex",
                         "concurrencyEnabled",
                         "bogus"};
const char* kTypes[] = {"Sequence", "Fallback", "Goto", "Checkpoint", "Wait", "Unknown"};

std::string fingerprint(const BehaviorTree& tree) {
  std::string text;
  for (const NodeState* node : tree.nodes())
    text +=
        std::to_string(node->id()) + fieldsToJson(node->definition()) + std::to_string(node->children().size()) + ";";
  return text;
}

behavior_msgs::ModificationRecord record(FuzzedDataProvider& input, std::uint64_t writer) {
  behavior_msgs::ModificationRecord r;
  r.writer_id = input.ConsumeBool() ? writer : input.ConsumeIntegral<std::uint64_t>();
  r.number = input.ConsumeIntegralInRange<std::uint32_t>(0, 50);
  r.stamp.fromSec(input.ConsumeFloatingPointInRange<double>(0.0, 100.0));
  return r;
}

void garbleSnapshot(FuzzedDataProvider& input, behavior_msgs::TreeSnapshot& snapshot) {
  auto size = [&] { return input.ConsumeIntegralInRange<std::size_t>(0, 12); };
  if (input.ConsumeBool()) snapshot.ids.resize(size());
  for (auto& id : snapshot.ids)
    if (input.ConsumeBool()) id = input.ConsumeIntegralInRange<std::uint32_t>(0, 20);
  if (input.ConsumeBool()) snapshot.child_counts.resize(size());
  for (auto& count : snapshot.child_counts)
    if (input.ConsumeBool()) count = input.ConsumeIntegral<std::uint16_t>();
  if (input.ConsumeBool()) snapshot.status_bits.resize(size());
  if (input.ConsumeBool()) snapshot.definition_revisions.resize(size());
  if (input.ConsumeBool()) snapshot.definition_ids.resize(size());
  for (auto& id : snapshot.definition_ids)
    if (input.ConsumeBool()) id = input.ConsumeIntegralInRange<std::uint32_t>(0, 20);
  if (input.ConsumeBool()) snapshot.sequence = input.ConsumeIntegral<std::uint64_t>();
  if (input.ConsumeBool()) snapshot.instance_id = input.ConsumeIntegral<std::uint64_t>();
  if (input.ConsumeBool()) snapshot.root_field_records.resize(size());
  int payloads = input.ConsumeIntegralInRange<int>(0, 4);
  for (int i = 0; i < payloads; ++i) {
    behavior_msgs::NodePayload payload;
    payload.id = input.ConsumeIntegralInRange<std::uint32_t>(0, 20);
    payload.definition_id = input.ConsumeIntegralInRange<std::uint32_t>(0, 20);
    payload.type = kTypes[input.ConsumeIntegralInRange<int>(0, 5)];
    payload.definition_json = input.ConsumeRandomLengthString(200);
    payload.definition_revision = input.ConsumeIntegral<std::uint32_t>();
    payload.field_records.resize(size());
    snapshot.full_payloads.push_back(payload);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  BehaviorFiles files(std::filesystem::temp_directory_path(), fuzzTypesRegistry());
  LoadResult loaded = files.parse(kTree, "fuzz");
  if (!loaded.ok()) std::abort();
  BehaviorTree tree(loaded.root);
  sync::RobotTreeSync robot(tree, 1, 99);
  robot.topologyChanged(1.0);
  sync::ReplicaTree replica(fuzzTypesRegistry(), 7);
  OperatorAuthority authority(AuthorityParameters{30.0, {"alice", "bob"}});
  double now = 2.0;
  auto pump = [&](int periods) {
    for (int i = 0; i < periods; ++i) {
      behavior_msgs::TreeSnapshot snapshot;
      robot.buildSnapshot(snapshot, now += 0.033, "fuzz.json");
      replica.applySnapshot(snapshot, 0.0);
      behavior_msgs::OperatorEdits edits;
      if (replica.takeEdits(edits)) robot.applyEdits(edits, 0.0, now);
    }
  };
  pump(3);

  while (input.remaining_bytes() > 0) {
    if (input.ConsumeBool()) {
      behavior_msgs::TreeSnapshot snapshot;
      robot.buildSnapshot(snapshot, now += 0.033, "fuzz.json");
      garbleSnapshot(input, snapshot);
      replica.applySnapshot(snapshot, input.ConsumeFloatingPointInRange<double>(-10.0, 10.0));
    } else {
      behavior_msgs::OperatorEdits edits;
      edits.sender_id = input.ConsumeBool() ? 7 : input.ConsumeIntegral<std::uint64_t>();
      edits.sequence = input.ConsumeIntegral<std::uint64_t>();
      int writes = input.ConsumeIntegralInRange<int>(0, 4);
      for (int i = 0; i < writes; ++i) {
        behavior_msgs::FieldWrite write;
        write.node_id = input.ConsumeIntegralInRange<std::uint32_t>(0, 10);
        write.field = kFields[input.ConsumeIntegralInRange<int>(0, 9)];
        write.value_json = input.ConsumeRandomLengthString(40);
        write.record = record(input, edits.sender_id);
        edits.writes.push_back(write);
      }
      for (int i = input.ConsumeIntegralInRange<int>(0, 3); i > 0; --i)
        edits.full_payload_requests.push_back(input.ConsumeIntegral<std::uint32_t>());
      edits.request_all = input.ConsumeBool();
      edits.operator_id = input.ConsumeBool() ? "alice" : input.ConsumeRandomLengthString(8);
      switch (input.ConsumeIntegralInRange<int>(0, 3)) {
        case 0: authority.request(edits.operator_id, now); break;
        case 1: authority.takeOver(edits.operator_id, input.ConsumeRandomLengthString(8), now); break;
        case 2: authority.release(edits.operator_id, now); break;
        default: break;
      }
      now += input.ConsumeFloatingPointInRange<double>(0.0, 40.0);  // past the lease now and then
      const std::string unauthorized = authority.authorizeEdit(edits.operator_id, now);
      const std::string before = fingerprint(tree);
      robot.applyEdits(edits, input.ConsumeFloatingPointInRange<double>(-10.0, 10.0), now, unauthorized);
      if (!unauthorized.empty() && fingerprint(tree) != before) {
        std::fprintf(stderr, "an edit from '%s' changed the tree without the lease (%s)\n", edits.operator_id.c_str(),
                     unauthorized.c_str());
        std::abort();
      }
      // The robot's tree stays valid whatever it is sent.
      if (!validateReferences(*tree.rootDefinition(), "fuzz", "").empty()) {
        std::fprintf(stderr, "robot tree invalid: %s\n",
                     formatProblems(validateReferences(*tree.rootDefinition(), "fuzz", "")).c_str());
        std::abort();
      }
    }
  }
  // Real snapshots bring the replica back to the robot's tree.
  pump(6);
  if (!replica.synchronized() || fingerprint(replica.tree()) != fingerprint(tree)) {
    behavior_msgs::OperatorEdits pending;
    bool has = replica.takeEdits(pending);
    std::fprintf(stderr,
                 "replica did not recover (synchronized=%d, pending=%zu, edits=%d requests=%zu all=%d)\nrobot:   "
                 "%s\nreplica: %s\n",
                 replica.synchronized(), replica.pendingWrites(), has, pending.full_payload_requests.size(),
                 pending.request_all, fingerprint(tree).c_str(), fingerprint(replica.tree()).c_str());
    std::abort();
  }
  return 0;
}
