#!/usr/bin/env bash
# ./bench.sh panel: UI-thread cost of one sync update of the behavior panel for a 500-node tree
# (target: at most 5 ms), with automatic execution changing leaf statuses every snapshot.
set -eo pipefail
source "$(dirname "$0")/private_ros.sh"
rosrun behavior_core make_bench_tree "$dir" 500
rosrun behavior_core behavior_executor __name:=panel_bench_executor _behaviors_dir:="$dir" _behavior:=Bench.json > "$dir/executor.log" 2>&1 &
rosrun rviz_behavior_panel panel_benchmark /panel_bench_executor 5
