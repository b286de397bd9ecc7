#!/usr/bin/env bash
# ./bench.sh wbc: whole-body controller figures, run after the workspace is built and sourced.
#  ik_solve_us: one control tick (IK + command handling + feed-forward) with every part active,
#    wbc_benchmark in a loop with a perfect robot (no ROS); mean, and p95 as a key.
#  sim_wbc_real_time_factor: simulator + controller in lockstep, camera on (10 Hz 320x180),
#    physics unbounded, WBC_BENCH_SECONDS of simulated time (standing 2 s, then walking 0.9 m
#    without the pelvis support); the sim reports the factor achieved.
#  walk_speed_mps: that walk's speed (pelvis travel over the plan's executing time), 0.3 m strides
#    with the default 0.7 s swing and 0.3 s transfer, without the corrective steps after the plan:
#    the gait's speed.
set -eo pipefail
WS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SECONDS_SIMULATED=${WBC_BENCH_SECONDS:-20}

bench_bin=$(catkin_find --first-only humanoid_wbc wbc_benchmark 2>/dev/null || echo "$WS_ROOT/devel/lib/humanoid_wbc/wbc_benchmark")
read -r mean p95 < <("$bench_bin" "$WS_ROOT/config/robots/humanoid.urdf" 3000 2>/dev/null)
echo "BENCH ik_solve_us p95=$p95 value=$mean unit=us"

source "$(dirname "${BASH_SOURCE[0]}")/private_ros.sh"
log=$dir/robot.log
/usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/wbc_walk.py" >"$dir/speed" 2>"${WBC_WALK_LOG:-$dir/walk.log}" &
walker=$!
if ! timeout $((SECONDS_SIMULATED * 4 + 60)) roslaunch humanoid_wbc robot.launch world:=door_right_pull \
    camera:=true real_time_factor:=0 duration:="$SECONDS_SIMULATED" \
    overrides:="$(dirname "${BASH_SOURCE[0]}")/wbc_no_corrective_steps.yaml" >"$log" 2>&1; then
  # The sim ends the launch (required node) when its duration is up; a failure shows in the log.
  grep -q 'real-time factor' "$log" || { echo "wbc bench: robot.launch failed, log:" >&2; tail -20 "$log" >&2; exit 1; }
fi
factor=$(grep -o 'real-time factor [0-9.]*' "$log" | tail -1 | awk '{print $3}')
[ -n "$factor" ] || { echo "wbc bench: no real-time factor reported" >&2; exit 1; }
# The walk is over long before the simulated time; a walker still waiting on the stopped clock goes.
kill "$walker" 2>/dev/null || true
speed=$(cat "$dir/speed" 2>/dev/null)
echo "BENCH sim_wbc_real_time_factor activity=walking camera=on value=$factor"
echo "BENCH walk_speed_mps stride=0.3 value=${speed:-0} unit=m/s"
