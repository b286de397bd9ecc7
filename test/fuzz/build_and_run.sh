#!/usr/bin/env bash
# Builds the JSON loader fuzz target with clang (libFuzzer + ASan + UBSan) and runs it for a bounded
# time from the example behaviors. Writes a JUnit result so the run counts in the test summary.
# usage: build_and_run.sh SECONDS RESULT_XML
set -uo pipefail
seconds=${1:-60}
result=${2:-/dev/null}
ws=$(cd "$(dirname "$0")/../.." && pwd)
out=$ws/build/fuzz
mkdir -p "$out/corpus" "$(dirname "$result")"
cp "$ws"/config/behaviors/examples/*.json "$ws"/config/behaviors/examples/*/*.json "$out/corpus/" 2>/dev/null

core=$ws/src/behavior_core
nodes=$ws/src/behavior_nodes_plugins
sources=$(ls "$core"/src/*.cpp | grep -v plugin_node_type_registry)
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$core/include" -I"$nodes/include" -I"$nodes/src" \
  "$ws/test/fuzz/behavior_json_fuzzer.cpp" $sources "$nodes/src/goto_executor.cpp" "$nodes/src/wait_executor.cpp" \
  -o "$out/behavior_json_fuzzer" || exit 1

start=$(date +%s)
"$out/behavior_json_fuzzer" -max_total_time="$seconds" -max_len=4096 -timeout=10 -print_final_stats=1 \
  -artifact_prefix="$out/" "$out/corpus" \
  > "$out/fuzz.log" 2>&1
status=$?
elapsed=$(( $(date +%s) - start ))
runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$out/fuzz.log" | awk '{print $2}')
echo "fuzz: behavior_json_fuzzer ran ${runs:-?} inputs in ${elapsed}s, exit $status"
if [ "$status" -eq 0 ]; then
  printf '<testsuite name="fuzz" tests="1" failures="0" errors="0"><testcase classname="fuzz" name="behavior_json_fuzzer" time="%s"/></testsuite>\n' "$elapsed" > "$result"
else
  tail -40 "$out/fuzz.log"
  printf '<testsuite name="fuzz" tests="1" failures="1" errors="0"><testcase classname="fuzz" name="behavior_json_fuzzer" time="%s"><failure message="fuzzer found a crash; see build/fuzz/fuzz.log"/></testcase></testsuite>\n' "$elapsed" > "$result"
fi
exit "$status"
