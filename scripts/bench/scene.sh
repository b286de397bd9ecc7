#!/usr/bin/env bash
# ./bench.sh scene: the perception front end's cost per camera frame (scene_objects_plugins).
set -eo pipefail
WS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bench_bin=$(catkin_find --first-only scene_objects_plugins hsv_ball_detector_benchmark 2>/dev/null ||
  echo "$WS_ROOT/devel/lib/scene_objects_plugins/hsv_ball_detector_benchmark")
"$bench_bin" "${SCENE_BENCH_RUNS:-200}"
# Points in a shape on an HD720 cloud (the shape-contains check), against PCL's CropBox.
"$(dirname "$bench_bin")/shape_count_benchmark" "${SHAPE_BENCH_RUNS:-50}"
# The operator's first-person overlay: rgb8 to bgr8 and a door scene drawn (target: 5 ms at 320x180).
"$(dirname "$bench_bin")/scene_overlay_benchmark" "${SCENE_BENCH_RUNS:-200}"
