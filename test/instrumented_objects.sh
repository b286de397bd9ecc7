# Sourced by test/fuzz/build_and_run.sh and test/sanitizers/build_and_run.sh: the ROS-free library
# sources both stages link, compiled once with clang under ASan + UBSan and libFuzzer's coverage
# instrumentation. The sanitizer runtime defines the coverage callbacks, so a plain gtest links the
# same objects the fuzz targets do; the stage that runs second finds them up to date.
# Needs: ws (the workspace root) and devel (the devel space with the generated message headers).

instrumented_dir=$ws/build/instrumented
pcl_include=$(ls -d /usr/include/pcl-1.* | head -1)
# Line tables only: sanitizer reports keep file and line, and compiling is faster than with -g.
instrumented_flags=(-std=c++17 -O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined
                    -fno-sanitize-recover=undefined -I/usr/include/eigen3
                    -I"$ws/src/behavior_core/include" -I"$ws/src/behavior_nodes_plugins/include"
                    -I"$ws/src/behavior_nodes_plugins/src" -I"$devel/include"
                    -I"$ws/src/scene_objects_plugins/include" -I"$pcl_include")

# ccache where installed, as the catkin build uses it (ws_compiler_cache: workspace-relative keys).
source "$ws/scripts/workspace.sh"
export INSTRUMENTED_CCACHE=$(command -v ccache)

# An object is stale when it, or its dependency list, is missing, or a file it was built from is newer.
instrumented_stale() {  # OBJECT
  local object=$1 dependency
  [ -f "$object" ] && [ -f "$object.d" ] || return 0
  for dependency in $(sed -e 's/^[^:]*://' -e 's/\\$//' "$object.d"); do
    [ "$dependency" -nt "$object" ] && return 0
  done
  return 1
}

# instrumented_objects LOG SOURCES...: compiles the stale ones (two at a time), prints every object;
# fails, with the compiler's output in LOG, if one does not compile.
instrumented_objects() {
  local log=$1 src object stale=() objects=()
  shift
  mkdir -p "$instrumented_dir"
  # Objects built with other flags are not reused.
  if [ "$(cat "$instrumented_dir/flags" 2>/dev/null)" != "${instrumented_flags[*]}" ]; then
    rm -f "$instrumented_dir"/*.o "$instrumented_dir"/*.o.d
    echo "${instrumented_flags[*]}" > "$instrumented_dir/flags"
  fi
  for src in "$@"; do
    object=$instrumented_dir/$(basename "$src" .cpp).o
    objects+=("$object")
    instrumented_stale "$object" && stale+=("$src")
  done
  : > "$log"
  if [ ${#stale[@]} -gt 0 ]; then
    printf '%s\n' "${stale[@]}" |
      (ws_compiler_cache && xargs -P 2 -I{} sh -c \
        'o="$0/$(basename {} .cpp).o"; $INSTRUMENTED_CCACHE clang++ "$@" -fsanitize=fuzzer-no-link -MMD -MF "$o.d" -c {} -o "$o"' \
        "$instrumented_dir" "${instrumented_flags[@]}") > "$log" 2>&1 || return 1
  fi
  echo "${objects[@]}"
}

# The library sources, by library. Not: the plugin registries and exports (pluginlib), the color
# detector, overlay and selected-goal markers (OpenCV; their own gtests), the benchmarks.
instrumented_core_sources() { ls "$ws"/src/behavior_core/src/*.cpp | grep -v plugin_node_type_registry; }
instrumented_sync_sources() { ls "$ws"/src/behavior_core/src/sync/*.cpp; }
# What the action definitions need without ROS: nominal durations, presets, the walk planner, the screw.
instrumented_action_sources() {
  local name
  for name in action_nominal_durations joint_presets pose_math footstep_resolution turn_walk_turn_planner screw_helix; do
    echo "$ws/src/behavior_nodes_plugins/src/$name.cpp"
  done
}
# The behavior scene's core: PCL for the door's plane fit, Ceres for its hinge fit, OctoMap for the map.
instrumented_scene_sources() {
  ls "$ws"/src/scene_objects_plugins/src/*.cpp | grep -v -e plugin_exports -e plugin_object_type_registry \
    -e hsv_ball_detector -e scene_overlay -e selected_goal_markers -e _benchmark
}
instrumented_scene_libraries=(-lpcl_segmentation -lpcl_sample_consensus -lpcl_search -lpcl_kdtree -lpcl_common
                              -loctomap -loctomath -lceres -lglog)
