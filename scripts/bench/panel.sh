#!/usr/bin/env bash
# ./bench.sh panel: UI-thread cost of one sync update of the behavior panel for a 500-node tree
# (target: at most 5 ms), with automatic execution changing leaf statuses every snapshot.
set -eo pipefail
dir=$(mktemp -d)
port=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI=http://localhost:$port
cleanup() { kill $(jobs -p) 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$dir"; }
trap cleanup EXIT
roscore -p "$port" > "$dir/roscore.log" 2>&1 &
rosrun behavior_core make_bench_tree "$dir" 500
until rosnode list > /dev/null 2>&1; do sleep 0.2; done
rosrun behavior_core behavior_executor __name:=panel_bench_executor _behaviors_dir:="$dir" _behavior:=Bench.json > "$dir/executor.log" 2>&1 &
rosrun rviz_behavior_panel panel_benchmark /panel_bench_executor 5
