#!/usr/bin/env bash
# ./bench.sh scene: the perception front end's cost per camera frame (scene_objects_plugins), offline
# programs first, then the scene thread's share of a core on the live simulator.
set -eo pipefail
WS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bench_bin=$(catkin_find --first-only scene_objects_plugins hsv_ball_detector_benchmark 2>/dev/null ||
  echo "$WS_ROOT/devel/lib/scene_objects_plugins/hsv_ball_detector_benchmark")
"$bench_bin" "${SCENE_BENCH_RUNS:-200}"
# Points in a shape on an HD720 cloud (the shape-contains check), against PCL's CropBox.
"$(dirname "$bench_bin")/shape_count_benchmark" "${SHAPE_BENCH_RUNS:-50}"
# The operator's first-person overlay: rgb8 to bgr8 and a door scene drawn (target: 5 ms at 320x180).
"$(dirname "$bench_bin")/scene_overlay_benchmark" "${SCENE_BENCH_RUNS:-200}"
# The scene per camera image (a door: cloud, masks, tracker, the Door refitted), the Door's fit and the tracker.
"$(dirname "$bench_bin")/scene_benchmark" "${SCENE_UPDATE_RUNS:-50}"
# The perception thread's share of one core with the camera at 10 Hz of sim time, live: the door
# world, the controller, and the executor hosting the scene and running RightPullDoor.json.
source "$WS_ROOT/scripts/bench/private_ros.sh"
roslaunch humanoid_wbc robot.launch world:=door_right_pull_at_lever camera:=true headless:=true >"$dir/robot.log" 2>&1 &
roslaunch behavior_core executor.launch behavior:=door/RightPullDoor.json behaviors_dir:="$WS_ROOT/config/behaviors" \
  auto:=true scene_plugin:=scene_objects_plugins/RosScene >"$dir/executor.log" 2>&1 &
python3 "$WS_ROOT/scripts/bench/scene_cpu_share.py" --seconds "${SCENE_CPU_SECONDS:-20}"
