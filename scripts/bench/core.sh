#!/usr/bin/env bash
# ./bench.sh core: tick cost per node and JSON load time (behavior_core).
set -eo pipefail
rosrun behavior_core core_benchmark
