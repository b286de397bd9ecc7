#!/usr/bin/env bash
# One probe walk on open floor (tuning, not part of ./bench.sh): the simulator and the controller
# with an optional overrides YAML, then wbc_walk_probe.py with the remaining arguments.
#   bash scripts/bench/wbc_walk_probe.sh [OVERRIDES.yaml|-] [--stride 0.4 --distance 2 ...]
# Prints the probe's PROBE line. Run after the workspace is built and sourced.
set -eo pipefail
overrides=${1:--}
shift || true
[ "$overrides" = "-" ] && overrides=""
[ -z "$overrides" ] || overrides=$(realpath "$overrides")
source "$(dirname "${BASH_SOURCE[0]}")/private_ros.sh"
roslaunch humanoid_wbc robot.launch world:=open_floor camera:=false real_time_factor:=0 duration:=0 \
    overrides:="$overrides" >"$dir/robot.log" 2>&1 &
/usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/wbc_walk_probe.py" "$@" 2>"$dir/probe.log" ||
  { echo "probe failed:"; tail -5 "$dir/probe.log"; tail -20 "$dir/robot.log"; }
