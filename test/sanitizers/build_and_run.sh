#!/usr/bin/env bash
# The core (with the authority lease and the edit log), sync, action-math and scene libraries and
# the gtests that need no ROS master, built with clang under AddressSanitizer +
# UndefinedBehaviorSanitizer and run; every gtest writes its JUnit
# result, so a sanitizer report (which aborts the test) counts as a failure in ./test.sh's summary.
# A failed build counts too. Needs the generated message headers of a normal build (devel/include).
# The library objects are the fuzz stage's (test/instrumented_objects.sh): built once for both.
# usage: build_and_run.sh RESULT_DIR   (DEVEL_DIR defaults to devel/)
set -uo pipefail
ws=$(cd "$(dirname "$0")/../.." && pwd)
results=${1:-$ws/build/test_results/sanitizers}
devel=${DEVEL_DIR:-$ws/devel}
out=$ws/build/sanitizers
mkdir -p "$out" "$results"
source "$ws/test/instrumented_objects.sh"
core=$ws/src/behavior_core
nodes=$ws/src/behavior_nodes_plugins
scene=$ws/src/scene_objects_plugins
libs=(-lyaml-cpp -lroscpp_serialization -lrostime -lgtest_main -lgtest -pthread)

fail_build() {  # NAME LOG
  printf '<testsuite name="sanitizers" tests="1" failures="1" errors="0"><testcase classname="sanitizers" name="%s"><failure message="build failed: see %s"/></testcase></testsuite>\n' \
    "$1" "$2" > "$results/sanitizers-$1.xml"
  echo "sanitizers: $1 failed to build, see $2" >&2
}

status=0
if ! core_objects=$(instrumented_objects "$out/libraries.build.log" $(instrumented_core_sources) \
                      $(instrumented_sync_sources) $(instrumented_action_sources)); then
  fail_build libraries "$out/libraries.build.log"
  exit 1
fi

# The gtests: NAME SOURCE LIBRARY-GROUP, where core links the core, sync and action objects and
# scene adds the scene's objects and libraries (when they built).
tests=()
for feature in field_declaration behavior_tree_ids json_files file_references bad_input mirror execute_after \
               tree_editor_mirror sync_merge operator_authority edit_log authoring_report edit_history replay_timeline \
               mirror_table_file; do
  tests+=("$feature $core/test/test_$feature.cpp core")
done
for feature in turn_walk_turn_planner footstep_resolution screw_helix joint_presets; do
  tests+=("$feature $nodes/test/test_$feature.cpp core")
done
if scene_objects=$(instrumented_objects "$out/scene_library.build.log" $(instrumented_scene_sources)); then
  for feature in persistent_detections mask_points detected_object composite_frame approach_table door_object \
                 hinge_fit shape_count shape_contains_condition object_stable_condition occupancy_map \
                 region_clear_condition scene scene_action scene_image_update; do
    tests+=("scene_$feature $scene/test/test_$feature.cpp scene")
  done
else
  fail_build scene_library "$out/scene_library.build.log"
  status=1
fi

# Every gtest binary is compiled and linked two at a time, then they run one by one.
build_one() {  # NAME SOURCE GROUP: leaves no binary when it fails
  local extra=()
  rm -f "$out/$1"
  [ "$3" = scene ] && extra=($scene_objects "${instrumented_scene_libraries[@]}")
  clang++ "${instrumented_flags[@]}" -DHUMANOID_MIRROR_TABLE="\"$ws/config/robots/humanoid_mirror.yaml\"" "$2" \
    $core_objects "${extra[@]}" "${libs[@]}" -o "$out/$1" > "$out/$1.build.log" 2>&1
}
building=0
for entry in "${tests[@]}"; do
  build_one $entry &
  building=$((building + 1))
  if [ $building -ge 2 ]; then wait -n; building=$((building - 1)); fi
done
wait

for entry in "${tests[@]}"; do
  read -r name _ <<< "$entry"
  if [ ! -x "$out/$name" ]; then
    fail_build "$name" "$out/$name.build.log"
    status=1
    continue
  fi
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
    "$out/$name" --gtest_output=xml:"$results/sanitizers-$name.xml" > "$out/$name.log" 2>&1
  code=$?
  if [ $code -ne 0 ]; then
    status=1
    tail -30 "$out/$name.log"
    # A sanitizer abort leaves no gtest XML: record it.
    grep -q "<testsuites" "$results/sanitizers-$name.xml" 2>/dev/null ||
      printf '<testsuite name="sanitizers" tests="1" failures="1" errors="0"><testcase classname="sanitizers" name="%s"><failure message="exit %s: see %s"/></testcase></testsuite>\n' \
        "$name" "$code" "$out/$name.log" > "$results/sanitizers-$name.xml"
  fi
  echo "sanitizers: $name exit $code"
done
exit $status
