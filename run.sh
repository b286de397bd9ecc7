#!/usr/bin/env bash
# Main job: install what is missing, build, and run the main demo.
# Headless: the door traversal demo (launch/demo.launch task:=door_right_pull): the simulated robot
# perceives the door, walks to its lever and pulls it open; one line per leaf as it starts and ends,
# then a summary with the phase times (the whole launch log: build/demo_run.log).
# With a display: the same demo with the operator view (rviz with the behavior panel), left running.
set -eo pipefail
source "$(dirname "$0")/scripts/workspace.sh"
ws_install_deps
ws_build
cd "$WS_ROOT"
export PATH=/usr/bin:$PATH  # Debian's python3 has the ROS modules
if [ -n "${DISPLAY:-}" ]; then
  echo "== door traversal demo with the operator view (Ctrl+C to stop) =="
  roslaunch launch/demo.launch task:=door_right_pull rviz:=true
else
  echo "== door traversal demo, headless: the robot perceives the door, walks to the lever, pulls it open =="
  roslaunch launch/demo.launch task:=door_right_pull exit_when_done:=true 2>&1 | tee build/demo_run.log |
    sed -u 's/\x1b\[[0-9;]*m//g' | grep --line-buffered -oE '\[ *[0-9.]+ s\] .*|summary: .*|phases: .*|^  [A-Za-z].*|.*(ERROR|FATAL).*'
fi
