#!/usr/bin/env bash
# Benchmarks: ./bench.sh [GROUP]. Each group is scripts/bench/GROUP.sh and prints
# "BENCH <name> key=value... value=<number>" lines. Without GROUP every group runs.
set -eo pipefail
source "$(dirname "$0")/scripts/workspace.sh"
ws_install_deps
ws_build
cd "$WS_ROOT"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
groups=("$@")
if [ ${#groups[@]} -eq 0 ]; then
  for script in scripts/bench/*.sh; do
    [ "$(basename "$script")" = private_ros.sh ] || groups+=("$(basename "$script" .sh)")
  done
fi
for group in "${groups[@]}"; do
  script=scripts/bench/$group.sh
  if [ ! -f "$script" ]; then
    echo "unknown benchmark group '$group' (known: $(ls scripts/bench | grep -v private_ros | sed 's/\.sh$//' | xargs))" >&2
    exit 2
  fi
  echo "== $group"
  bash "$script"
done
