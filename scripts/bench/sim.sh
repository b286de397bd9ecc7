#!/usr/bin/env bash
# ./bench.sh sim: simulator speed and camera cost, run after the workspace is built and sourced.
# Each world runs headless with the camera at 10 Hz (320x180) and the robot standing under the
# joint_hold controller, physics unbounded (~real_time_factor 0), for SIM_BENCH_SECONDS of
# simulated time; the sim node reports the real-time factor it achieved.
set -eo pipefail
WS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SECONDS_SIMULATED=${SIM_BENCH_SECONDS:-20}
WORLDS=${SIM_BENCH_WORLDS:-"door_right_pull door_right_push door_left_pull door_left_push break_room_left_pull table_balls two_tables table_bottle_door"}
export ROS_MASTER_URI=${SIM_BENCH_MASTER:-http://localhost:11391}  # a private master: no clash with a running system

for world in $WORLDS; do
  log=$(mktemp)
  if ! timeout $((SECONDS_SIMULATED * 3 + 60)) roslaunch bullet_sim sim.launch world:="$world" real_time_factor:=0 \
      joint_hold:=true duration:="$SECONDS_SIMULATED" >"$log" 2>&1; then
    echo "sim bench: world $world failed, log:" >&2
    tail -20 "$log" >&2
    rm -f "$log"
    exit 1
  fi
  factor=$(grep -o 'real-time factor [0-9.]*' "$log" | tail -1 | awk '{print $3}')
  rm -f "$log"
  [ -n "$factor" ] || { echo "sim bench: no real-time factor reported for $world" >&2; exit 1; }
  echo "BENCH real_time_factor world=$world value=$factor"
done

# One full head-camera frame (render, detections, stereo noise, back-projection) at full resolution.
bench_bin=$(catkin_find --first-only bullet_sim camera_benchmark 2>/dev/null || echo "$WS_ROOT/devel/lib/bullet_sim/camera_benchmark")
for res in 1280x720 320x180; do
  ms=$("$bench_bin" "$WS_ROOT/config/robots/humanoid.yaml" "$WS_ROOT/config/worlds/door_right_pull.yaml" "${res%x*}" "${res#*x}" 30 | awk '{print $1}')
  echo "BENCH camera_frame_ms res=$res value=$ms"
done
