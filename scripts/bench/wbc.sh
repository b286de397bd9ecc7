#!/usr/bin/env bash
# ./bench.sh wbc: whole-body controller figures, run after the workspace is built and sourced.
#  ik_solve_us: one control tick (IK + command handling + feed-forward) with every part active,
#    wbc_benchmark in a loop with a perfect robot (no ROS); mean, and p95 as a key.
#  sim_wbc_real_time_factor: simulator + controller in lockstep, camera on (10 Hz 320x180),
#    physics unbounded, WBC_BENCH_SECONDS of simulated time (standing 2 s, then walking 0.9 m
#    without the pelvis support); the sim reports the factor achieved. WBC_BENCH_NODELETS=false
#    runs them as two processes instead of robot.launch's nodelets.
#  lockstep_wait_us: in that run, the simulator's wall time waiting per joint state for the
#    controller's command (the round trip: wake-up, base pose, tick, command back).
#  walk_speed_mps stride=0.3: that walk's speed (pelvis travel over the plan's executing time), in
#    0.3 m strides (the door is 1.3 m ahead) at the default timing, without the corrective steps
#    after the plan: the gait's speed.
#  walk_speed_mps distance=2: the same on open floor over 2 m, in the planners' stride
#    (planned_step_length on /wbc/walking_limits), corrective steps off (wbc_walk_probe.sh).
#  approach_2m_s: a walk goal 2 m ahead on open floor as the walk-goal planner plans it (equal
#    strides of at most planned_step_length, the trailing foot closing at the goal), from the
#    command to standing still at the goal, corrective steps included; nan when it fails or falls.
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
    camera:=true real_time_factor:=0 duration:="$SECONDS_SIMULATED" nodelets:="${WBC_BENCH_NODELETS:-true}" \
    overrides:="$(dirname "${BASH_SOURCE[0]}")/wbc_no_corrective_steps.yaml" >"$log" 2>&1; then
  # The sim ends the launch (required node) when its duration is up; a failure shows in the log.
  grep -q 'real-time factor' "$log" || { echo "wbc bench: robot.launch failed, log:" >&2; tail -20 "$log" >&2; exit 1; }
fi
factor=$(grep -o 'real-time factor [0-9.]*' "$log" | tail -1 | awk '{print $3}')
[ -n "$factor" ] || { echo "wbc bench: no real-time factor reported" >&2; exit 1; }
# The walk is over long before the simulated time; a walker still waiting on the stopped clock goes.
kill "$walker" 2>/dev/null || true
speed=$(cat "$dir/speed" 2>/dev/null)
nodelets=${WBC_BENCH_NODELETS:-true}
echo "BENCH sim_wbc_real_time_factor activity=walking camera=on nodelets=$nodelets value=$factor"
# The lockstep's round trip: the simulator's wall time waiting for each answer of the controller.
wait_us=$(grep -o '([0-9]* us per joint state)' "$log" | tail -1 | tr -dc '0-9')
echo "BENCH lockstep_wait_us activity=walking nodelets=$nodelets value=${wait_us:-nan} unit=us"
echo "BENCH walk_speed_mps stride=0.3 value=${speed:-0} unit=m/s"

# Open floor, 2 m in the planners' stride: the gait's speed, then the approach with its corrections.
probe() {
  bash "$(dirname "${BASH_SOURCE[0]}")/wbc_walk_probe.sh" "$1" --stride 0 --distance 2 | grep '^PROBE' || true
}
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }
gait=$(probe "$(dirname "${BASH_SOURCE[0]}")/wbc_no_corrective_steps.yaml")
approach=$(probe -)
echo "BENCH walk_speed_mps distance=2 stride=$(echo "$gait" | field stride) value=$(echo "$gait" | field speed | grep . || echo 0) unit=m/s"
still=$(echo "$approach" | field still_after)
[ "$(echo "$approach" | field completed)" = 1 ] && [ "$(echo "$approach" | field fell)" = 0 ] || still=nan
echo "BENCH approach_2m_s stride=$(echo "$approach" | field stride) corrections=$(echo "$approach" | field corrections) value=${still:-nan} unit=s"
