#!/usr/bin/env bash
# ./bench.sh sync: wire bytes, edit latency and late-join time for a 500-node tree on loopback, then
# with robot and operators on two hosts (network namespaces joined by a veth pair; root only), directly
# and through a relay dropping 30% each way (lines keyed link=veth hosts=2 loss=...).
set -eo pipefail
source "$(dirname "$0")/private_ros.sh"
rosrun behavior_core make_bench_tree "$dir" 500
rosrun behavior_core behavior_executor __name:=bench_executor _behaviors_dir:="$dir" _behavior:=Bench.json > "$dir/executor.log" 2>&1 &
rosrun behavior_core sync_benchmark /bench_executor
"$(dirname "$0")/../../test/multi_machine/run.sh" "$dir/multi_machine" --bench
