#!/usr/bin/env bash
# The core (with the authority lease and the edit log), sync, action-math and scene libraries and
# the gtests that need no ROS master, built with clang under AddressSanitizer +
# UndefinedBehaviorSanitizer and run; every gtest writes its JUnit
# result, so a sanitizer report (which aborts the test) counts as a failure in ./test.sh's summary.
# A failed build counts too. Needs the generated message headers of a normal build (devel/include).
# usage: build_and_run.sh RESULT_DIR   (DEVEL_DIR defaults to devel/)
set -uo pipefail
ws=$(cd "$(dirname "$0")/../.." && pwd)
results=${1:-$ws/build/test_results/sanitizers}
devel=${DEVEL_DIR:-$ws/devel}
out=$ws/build/sanitizers
mkdir -p "$out/obj" "$results"
core=$ws/src/behavior_core
nodes=$ws/src/behavior_nodes_plugins

flags=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined
       -I"$core/include" -I"$nodes/include" -I"$devel/include" -I/usr/include/eigen3)
libs=(-lyaml-cpp -lroscpp_serialization -lrostime -lgtest_main -lgtest -pthread)

fail_build() {  # NAME LOG
  printf '<testsuite name="sanitizers" tests="1" failures="1" errors="0"><testcase classname="sanitizers" name="%s"><failure message="build failed: see %s"/></testcase></testsuite>\n' \
    "$1" "$2" > "$results/sanitizers-$1.xml"
  echo "sanitizers: $1 failed to build, see $2" >&2
}

# One object per library source, compiled once (in parallel, two at a time).
sources=$(ls "$core"/src/*.cpp "$core"/src/sync/*.cpp | grep -v plugin_node_type_registry)
sources="$sources $(ls "$nodes"/src/{footstep_resolution,joint_presets,pose_math,screw_helix,turn_walk_turn_planner,action_nominal_durations}.cpp)"
objects=()
for src in $sources; do
  objects+=("$out/obj/$(basename "$src" .cpp).o")
done
printf '%s\n' $sources | xargs -P 2 -I{} sh -c 'clang++ "$@" -c {} -o "'"$out"'/obj/$(basename {} .cpp).o"' _ "${flags[@]}" \
  > "$out/libraries.build.log" 2>&1 || { fail_build libraries "$out/libraries.build.log"; exit 1; }

status=0
run() {  # NAME TEST-SOURCE [MORE OBJECTS AND LIBRARIES...]
  local name=$1 source=$2
  shift 2
  if ! clang++ "${flags[@]}" "$source" "${objects[@]}" "$@" "${libs[@]}" -o "$out/$name" > "$out/$name.build.log" 2>&1; then
    fail_build "$name" "$out/$name.build.log"
    status=1
    return
  fi
  # Definitions the gtests' CMake would pass.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
    "$out/$name" --gtest_output=xml:"$results/sanitizers-$name.xml" > "$out/$name.log" 2>&1
  local code=$?
  if [ $code -ne 0 ]; then
    status=1
    tail -30 "$out/$name.log"
    # A sanitizer abort leaves no gtest XML: record it.
    grep -q "<testsuites" "$results/sanitizers-$name.xml" 2>/dev/null ||
      printf '<testsuite name="sanitizers" tests="1" failures="1" errors="0"><testcase classname="sanitizers" name="%s"><failure message="exit %s: see %s"/></testcase></testsuite>\n' \
        "$name" "$code" "$out/$name.log" > "$results/sanitizers-$name.xml"
  fi
  echo "sanitizers: $name exit $code"
}

for feature in field_declaration behavior_tree_ids json_files file_references bad_input mirror execute_after \
               tree_editor_mirror sync_merge operator_authority edit_log authoring_report edit_history replay_timeline; do
  run "$feature" "$core/test/test_$feature.cpp"
done
flags+=(-DHUMANOID_MIRROR_TABLE="\"$ws/config/robots/humanoid_mirror.yaml\"")
run mirror_table_file "$core/test/test_mirror_table_file.cpp"
for feature in turn_walk_turn_planner footstep_resolution screw_helix joint_presets; do
  run "$feature" "$nodes/test/test_$feature.cpp"
done

# The behavior scene's core library (the sources the scene fuzz target builds: no pluginlib, no ROS
# node code, not the OpenCV detector, overlay or selected-goal markers) with PCL for the door's plane
# fit, Ceres for its hinge fit and OctoMap for the occupancy map, and its gtests.
scene=$ws/src/scene_objects_plugins
pcl_include=$(ls -d /usr/include/pcl-1.* | head -1)
scene_sources=$(ls "$scene"/src/*.cpp | grep -v -e plugin_exports -e plugin_object_type_registry -e hsv_ball_detector -e selected_goal_markers \
                -e scene_overlay -e _benchmark)
flags+=(-I"$scene/include" -I"$pcl_include")
mkdir -p "$out/scene_obj"
scene_objects=()
for src in $scene_sources; do
  scene_objects+=("$out/scene_obj/$(basename "$src" .cpp).o")
done
if printf '%s\n' $scene_sources |
     xargs -P 2 -I{} sh -c 'clang++ "$@" -c {} -o "'"$out"'/scene_obj/$(basename {} .cpp).o"' _ "${flags[@]}" \
       > "$out/scene_library.build.log" 2>&1; then
  scene_libs=(-lpcl_segmentation -lpcl_sample_consensus -lpcl_search -lpcl_kdtree -lpcl_common -loctomap -loctomath
              -lceres -lglog)
  for feature in persistent_detections mask_points detected_object composite_frame approach_table door_object \
                 hinge_fit shape_count shape_contains_condition object_stable_condition occupancy_map region_clear_condition \
                 scene scene_action scene_image_update; do
    run "scene_$feature" "$scene/test/test_$feature.cpp" "${scene_objects[@]}" "${scene_libs[@]}"
  done
else
  fail_build scene_library "$out/scene_library.build.log"
  status=1
fi
exit $status
