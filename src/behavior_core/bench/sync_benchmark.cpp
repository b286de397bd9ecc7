// Benchmark of synchronization over loopback against a running executor with a 500-node tree
// (started by scripts/bench/sync.sh): wire bytes per second idle and while editing, edit latency
// from one operator to another, and the time a late joiner takes to hold the whole tree.
#include <algorithm>
#include <cstdio>
#include <vector>

#include <ros/ros.h>

#include <behavior_msgs/OperatorEdits.h>
#include <behavior_msgs/TreeSnapshot.h>

#include "behavior_core/plugin_node_type_registry.h"
#include "behavior_core/ros/operator_replica.h"

using namespace behavior_core;

namespace {

void spinFor(double seconds) {
  ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    ros::WallDuration(0.0005).sleep();
  }
}

template <class Message>
std::size_t wireSize(const Message& message) {
  return ros::serialization::serializationLength(message) + 4;  // TCPROS length prefix
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(p * values.size()))];
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sync_benchmark", ros::init_options::AnonymousName);
  ros::NodeHandle handle;
  const std::string executor = argc > 1 ? argv[1] : "/behavior_executor";
  PluginNodeTypeRegistry registry;

  std::size_t snapshot_bytes = 0, edit_bytes = 0;
  ros::Subscriber count_snapshots = handle.subscribe<behavior_msgs::TreeSnapshot>(
      executor + "/tree_state", 10,
      [&](const behavior_msgs::TreeSnapshot::ConstPtr& m) { snapshot_bytes += wireSize(*m); });
  ros::Subscriber count_edits = handle.subscribe<behavior_msgs::OperatorEdits>(
      executor + "/operator_edits", 100,
      [&](const behavior_msgs::OperatorEdits::ConstPtr& m) { edit_bytes += wireSize(*m); });

  OperatorReplica writer(handle, executor, registry), reader(handle, executor, registry);
  if (!writer.waitForSync(30.0) || !reader.waitForSync(10.0)) {
    std::fprintf(stderr, "no tree from %s\n", executor.c_str());
    return 1;
  }
  const std::size_t nodes = writer.replica().tree().nodes().size();
  spinFor(1.0);

  // Idle: what one operator receives, per second.
  snapshot_bytes = 0;
  const double window = 5.0;
  spinFor(window);
  std::printf("BENCH sync_idle_bytes_per_s nodes=%zu value=%.0f\n", nodes, snapshot_bytes / window);

  // Editing: one field write every 100 ms on the first leaf, timed to the other replica.
  NodeId target = writer.replica().tree().leaves().front()->id();
  std::vector<double> latencies_ms;
  snapshot_bytes = 0;
  edit_bytes = 0;
  ros::WallTime edit_start = ros::WallTime::now();
  for (int i = 0; i < 100 && ros::ok(); ++i) {
    const double value = 10.0 + 0.01 * (i + 1);
    ros::WallTime sent = ros::WallTime::now();
    writer.setField(target, "duration", std::to_string(value));
    bool seen = false;
    ros::WallTime deadline = sent + ros::WallDuration(1.0);
    while (!seen && ros::WallTime::now() < deadline) {
      ros::spinOnce();
      const auto* field = static_cast<const BoundField<double>*>(
          reader.replica().tree().find(target)->definition().fields().find("duration"));
      seen = std::abs(field->value() - value) < 1e-9;
      if (!seen) ros::WallDuration(0.0002).sleep();
    }
    if (seen) latencies_ms.push_back((ros::WallTime::now() - sent).toSec() * 1000.0);
    spinFor(std::max(0.0, 0.1 - (ros::WallTime::now() - sent).toSec()));
  }
  double edit_seconds = (ros::WallTime::now() - edit_start).toSec();
  std::printf("BENCH sync_edit_bytes_per_s nodes=%zu value=%.0f\n", nodes,
              (snapshot_bytes + edit_bytes) / edit_seconds);
  if (latencies_ms.size() < 100)
    std::fprintf(stderr, "%zu of 100 edits never reached the other replica\n", 100 - latencies_ms.size());
  if (!latencies_ms.empty()) {
    std::printf("BENCH sync_edit_latency_p50_ms nodes=%zu value=%.1f\n", nodes, percentile(latencies_ms, 0.5));
    std::printf("BENCH sync_edit_latency_p99_ms nodes=%zu value=%.1f\n", nodes, percentile(latencies_ms, 0.99));
  }

  // Late joiners: from construction to holding the whole tree.
  std::vector<double> joins_ms;
  for (int i = 0; i < 10; ++i) {
    ros::WallTime start = ros::WallTime::now();
    OperatorReplica late(handle, executor, registry);
    while (ros::ok() && !late.replica().synchronized() && (ros::WallTime::now() - start).toSec() < 5.0) {
      ros::spinOnce();
      ros::WallDuration(0.0005).sleep();
    }
    if (late.replica().synchronized()) joins_ms.push_back((ros::WallTime::now() - start).toSec() * 1000.0);
  }
  if (!joins_ms.empty()) {
    std::printf("BENCH sync_late_join_ms nodes=%zu stat=median value=%.1f\n", nodes, percentile(joins_ms, 0.5));
    std::printf("BENCH sync_late_join_ms nodes=%zu stat=max value=%.1f\n", nodes, percentile(joins_ms, 1.0));
  }
  return latencies_ms.empty() || joins_ms.empty() ? 1 : 0;
}
