#!/usr/bin/env bash
# ./bench.sh sync: wire bytes, edit latency and late-join time for a 500-node tree on loopback.
set -eo pipefail
dir=$(mktemp -d)
port=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI=http://localhost:$port
cleanup() { kill $(jobs -p) 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$dir"; }
trap cleanup EXIT
roscore -p "$port" > "$dir/roscore.log" 2>&1 &
rosrun behavior_core make_bench_tree "$dir" 500
until rosnode list > /dev/null 2>&1; do sleep 0.2; done
rosrun behavior_core behavior_executor __name:=bench_executor _behaviors_dir:="$dir" _behavior:=Bench.json > "$dir/executor.log" 2>&1 &
rosrun behavior_core sync_benchmark /bench_executor
