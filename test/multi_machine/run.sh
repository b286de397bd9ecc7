#!/usr/bin/env bash
# Robot and operators on two machines, for real: the robot side (roscore, the executor on a 500-node
# tree, the lossy relay) runs in one Linux network namespace and the operators in another, joined by
# a veth pair, with ROS_MASTER_URI / ROS_IP networking between 10.231.0.1 (robot) and 10.231.0.2
# (operators). Checks that an operator on the other host syncs, edits and is acknowledged, and
# measures edit latency across the link, directly and through a relay dropping 30% each way (every
# edit must reach the other operator, under loss within 2 s).
# usage: run.sh [RESULT_DIR] [--bench]   (needs root for the namespaces; skips, saying why, without)
# --bench prints the BENCH lines only (./bench.sh sync). The workspace must be built and sourced.
set -uo pipefail
ws=$(cd "$(dirname "$0")/../.." && pwd)
results=${1:-$ws/build/test_results/multi_machine}
mode=${2:-test}
mkdir -p "$results"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
tag=$$
robot_ns=behavior_robot_$tag ops_ns=behavior_ops_$tag
robot_ip=10.231.0.1 ops_ip=10.231.0.2
master=http://$robot_ip:11311
dir=$(mktemp -d)
cases=()

junit() {  # writes the collected test cases (name|failure message or empty|skipped message or empty)
  local failures=0 skipped=0 body=""
  for entry in "${cases[@]}"; do
    IFS='|' read -r name failure skip <<<"$entry"
    body+="  <testcase classname=\"multi_machine\" name=\"$name\">"
    if [ -n "$failure" ]; then body+="<failure message=\"$failure\"/>"; failures=$((failures + 1)); fi
    if [ -n "$skip" ]; then body+="<skipped message=\"$skip\"/>"; skipped=$((skipped + 1)); fi
    body+="</testcase>"$'\n'
  done
  printf '<testsuite name="multi_machine" tests="%d" failures="%d" errors="0" skipped="%d">\n%s</testsuite>\n' \
    "${#cases[@]}" "$failures" "$skipped" "$body" > "$results/multi_machine.xml"
}
check() {  # NAME CONDITION-STATUS MESSAGE
  if [ "$2" -eq 0 ]; then cases+=("$1||"); echo "multi_machine: $1 ok"; else cases+=("$1|$3|"); echo "multi_machine: $1 FAILED: $3" >&2; fi
}
cleanup() {
  for ns in "$robot_ns" "$ops_ns"; do
    pids=$(ip netns pids "$ns" 2>/dev/null)
    [ -n "$pids" ] && kill $pids 2>/dev/null
  done
  sleep 1
  for ns in "$robot_ns" "$ops_ns"; do
    pids=$(ip netns pids "$ns" 2>/dev/null)
    [ -n "$pids" ] && kill -9 $pids 2>/dev/null
    ip netns del "$ns" 2>/dev/null
  done
  rm -rf "$dir"
}
trap cleanup EXIT
skip() {
  echo "multi_machine: skipped: $1" >&2
  cases+=("robot_and_operators_on_two_hosts||$1")
  [ "$mode" = --bench ] || junit
  exit 0
}

[ "$(id -u)" -eq 0 ] || skip "network namespaces need root (run as root to test across two hosts)"
ip netns add "$robot_ns" 2>"$dir/netns.err" || skip "cannot create a network namespace: $(cat "$dir/netns.err")"
ip netns add "$ops_ns"
ip link add "vr$tag" type veth peer name "vo$tag" 2>"$dir/veth.err" || skip "cannot create a veth pair: $(cat "$dir/veth.err")"
ip link set "vr$tag" netns "$robot_ns"
ip link set "vo$tag" netns "$ops_ns"
ip -n "$robot_ns" addr add "$robot_ip/24" dev "vr$tag"
ip -n "$ops_ns" addr add "$ops_ip/24" dev "vo$tag"
for ns in "$robot_ns" "$ops_ns"; do ip -n "$ns" link set lo up; done
ip -n "$robot_ns" link set "vr$tag" up
ip -n "$ops_ns" link set "vo$tag" up

on_robot() { ip netns exec "$robot_ns" env ROS_IP=$robot_ip ROS_MASTER_URI=$master ROS_HOME="$dir/robot_home" "$@"; }
on_operators() { ip netns exec "$ops_ns" env ROS_IP=$ops_ip ROS_MASTER_URI=$master ROS_HOME="$dir/ops_home" "$@"; }

on_robot roscore -p 11311 > "$dir/roscore.log" 2>&1 &
for _ in $(seq 1 100); do on_robot rosnode list > /dev/null 2>&1 && break; sleep 0.2; done
on_operators rosnode list > /dev/null 2>&1 ||
  skip "the operators' namespace cannot reach the master at $master over the veth pair"
on_robot rosrun behavior_core make_bench_tree "$dir" 500 > /dev/null
on_robot rosrun behavior_core behavior_executor __name:=bench_executor _behaviors_dir:="$dir" _behavior:=Bench.json \
  > "$dir/executor.log" 2>&1 &
on_robot rosrun behavior_core lossy_relay _robot:=/bench_executor _operators:=/lossy _drop:=0.3 > "$dir/relay.log" 2>&1 &

if [ "$mode" != --bench ]; then
  # An operator on the other host: a whole tree, an edit applied and acknowledged, seen on the robot.
  # The executor loads the 500-node tree after it starts: ask until the status names it (60 s).
  synced=1
  for _ in $(seq 1 30); do
    status=$(on_operators rosrun behavior_core behavior_cli --executor /bench_executor status 2>&1)
    echo "$status" | grep -q '"behavior": "Bench.json"' && { synced=0; break; }
    sleep 2
  done
  check operator_syncs_across_hosts $synced "behavior_cli status from the operators' host: $(echo "$status" |
    grep -v '^ *[]}{[]*,\?$' | head -3 | tr '"<>&\n' "'    ;"); executor: $(tail -2 "$dir/executor.log" | tr '"<>&\n' "'    ;")"
  leaf=$(echo "$status" | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["leaves"][0]["name"])' 2>/dev/null)
  edit=$(on_operators rosrun behavior_core behavior_cli --executor /bench_executor --operator remote_alice set "$leaf" duration 3.25 2>&1)
  check operator_edit_applied_across_hosts $? "set from the operators' host: $(echo "$edit" | tail -1 | tr '"<>&' "'    ")"
  seen=$(on_robot rosrun behavior_core behavior_cli --executor /bench_executor get "$leaf" 2>&1)
  echo "$seen" | grep -q '"duration": 3.25'
  check robot_holds_the_remote_edit $? "the robot's tree after the remote edit: $(echo "$seen" | grep duration | tr '"<>&' "'    ")"
  # remote_alice's edit took the authority lease; the benchmark's operators edit next.
  on_operators rosrun behavior_core behavior_cli --executor /bench_executor --operator remote_alice authority release \
    > /dev/null 2>&1
fi

# Edit latency from one operator to another through the robot, across the link; then 30% loss.
on_operators rosrun behavior_core sync_benchmark /bench_executor > "$dir/direct.txt" 2> "$dir/direct.err"
on_operators rosrun behavior_core sync_benchmark /lossy > "$dir/lossy.txt" 2> "$dir/lossy.err"
value() { sed -nE "s/^BENCH $1 .*value=([0-9.]+).*/\1/p" "$2" | head -1; }
direct_p99=$(value sync_edit_latency_p99_ms "$dir/direct.txt")
lossy_p99=$(value sync_edit_latency_p99_ms "$dir/lossy.txt")
if [ "$mode" = --bench ]; then
  for file in direct lossy; do
    loss=$([ $file = lossy ] && echo 0.3 || echo 0)
    sed -nE "s/^BENCH ([a-z0-9_]+) (.*)$/BENCH \1 link=veth hosts=2 loss=$loss \2/p" "$dir/$file.txt"
  done
  exit 0
fi
# Timing targets are the benchmark's (./bench.sh sync); the test requires every edit to arrive.
[ -n "$direct_p99" ] && ! grep -q "never reached" "$dir/direct.err"
check every_edit_reaches_the_other_operator_across_hosts $? "$(tail -1 "$dir/direct.err" | tr '"<>&' "'    ")"
! grep -q "never reached" "$dir/lossy.err" && awk -v v="${lossy_p99:-9999}" 'BEGIN { exit !(v <= 2000) }'
check edits_converge_within_2_s_under_30_percent_loss $? "p99 ${lossy_p99:-none} ms; $(grep 'never reached' "$dir/lossy.err" | tr '"<>&' "'    ")"
echo "multi_machine: edit latency p99 ${direct_p99} ms across hosts, ${lossy_p99} ms with 30% loss"
junit
