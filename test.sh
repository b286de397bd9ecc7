#!/usr/bin/env bash
# Every test: install what is missing, build, run gtest and rostest through catkin, fuzz the JSON
# loader and the sync messages for a bounded time, run the ROS-free gtests again under ASan+UBSan,
# put robot and operators on two hosts (network namespaces; skipped without root), check the house style (.clang-format, file sizes), and end with one line "N passed, N failed".
# FUZZ_SECONDS (default 30 per target) bounds the fuzz run.
set -eo pipefail
source "$(dirname "$0")/scripts/workspace.sh"
# Seconds per stage, printed before the last line: the whole run must stay well under CI's 90 minutes.
stage_times=() stage_start=$(date +%s)
stage_done() { local now; now=$(date +%s); stage_times+=("$1 $((now - stage_start)) s"); stage_start=$now; }
ws_install_deps
stage_done install
ws_build
stage_done build
ws_build_tests || ws_log "a test binary failed to build; its tests count as failed"
stage_done test-build
cd "$WS_ROOT"

# Every node's log lines reach the log as they are written: a process killed at a test's end (or
# hung) keeps what it printed, and the lines of the processes interleave in time order.
export ROSCONSOLE_STDOUT_LINE_BUFFERED=1
results=$WS_ROOT/build/test_results
rm -rf "$results"
# run_tests exits 0 even when tests fail; the results are read below.
catkin_make run_tests -j1 || ws_log "run_tests reported a problem; counting results"
stage_done gtest+rostest
test/fuzz/build_and_run.sh "${FUZZ_SECONDS:-30}" "$results/fuzz" || true
stage_done fuzz
test/sanitizers/build_and_run.sh "$results/sanitizers" || true
stage_done sanitizers
test/multi_machine/run.sh "$results/multi_machine" || true
stage_done multi_machine
scripts/check_format.sh "$results/style" || true
stage_done style

set +e
catkin_test_results --verbose "$results" > build/test_summary.txt 2>&1
summary_status=$?
set -e
# Which result files failed, and their first failure messages: CI shows only the output's end.
test/list_failures.py "$results" || true
test/slowest_tests.py "$results" || true
grep -E "^Summary" build/test_summary.txt || true
# "Summary: 123 tests, 0 errors, 1 failures, 0 skipped"
read -r total errors failures skipped < <(sed -nE 's/^Summary: ([0-9]+) tests, ([0-9]+) errors, ([0-9]+) failures, ([0-9]+) skipped.*/\1 \2 \3 \4/p' build/test_summary.txt)
total=${total:-0}; errors=${errors:-0}; failures=${failures:-0}; skipped=${skipped:-0}
failed=$((errors + failures))
passed=$((total - failed - skipped))
if [ "$total" -eq 0 ]; then failed=$((failed + 1)); ws_log "no test results found"; fi
if [ "$summary_status" -ne 0 ] && [ "$failed" -eq 0 ]; then failed=1; fi
echo "stages: $(IFS=,; echo "${stage_times[*]}" | sed 's/,/, /g')"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
