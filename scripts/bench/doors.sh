#!/usr/bin/env bash
# ./bench.sh doors: success rates of the door behaviors and the ball carry over seeded worlds, run
# after the workspace is built and sourced. Each behavior runs on seeds 1..DOOR_BENCH_SEEDS (20)
# through `rosrun integration_tests door_sweep` (one private ROS master per seed, headless,
# lockstep): a door run succeeds when the behavior finishes with no failed leaf, the robot stays
# up (also 3 s after the end), and the door opened at least 30 deg; a carry run when
# ball_carry.test would pass. About 45 s of wall time per door seed and 60 s per carry seed on
# 2 cores. DOOR_BENCH_KEEP=DIR keeps every run's logs and results there.
set -eo pipefail
N=${DOOR_BENCH_SEEDS:-20}
keep=${DOOR_BENCH_KEEP:-}
run() {  # behavior world
  local out args=(-q)
  [ -n "$keep" ] && args+=(--keep "$keep/$(basename "$1" .json)")
  out=$(rosrun integration_tests door_sweep "${args[@]}" "$1" "$2" "1-$N" 2>&1) || true
  echo "$out" | grep '^seed ' >&2
  local passed
  passed=$(echo "$out" | grep -c '^seed [0-9]*, OK' || true)
  echo "BENCH door_open_success_rate behavior=$1 seeds=$N value=$(awk -v p="$passed" -v n="$N" 'BEGIN{printf "%.2f", p/n}')"
}
run door/RightPullDoor.json door_right_pull_at_lever
run door/LeftPullDoor.json door_left_pull_at_lever
run carry/CarryBall.json ball_beside_robot
