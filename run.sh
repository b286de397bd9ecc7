#!/usr/bin/env bash
# Main job: install what is missing, build, and run the main demo.
# Headless: a dry run of the example door-like behavior with one injected failure, its trace printed.
# With a display: the same, then the operator view (rviz with the behavior panel) on a live executor
# running that behavior.
set -eo pipefail
source "$(dirname "$0")/scripts/workspace.sh"
ws_install_deps
ws_build
cd "$WS_ROOT"
echo "== dry run of config/behaviors/examples/DoorLike.json (one failure injected to show the retry) =="
rosrun behavior_core behavior_tool dry-run config/behaviors/examples/DoorLike.json --fail "Lever turned:1"
if [ -n "${DISPLAY:-}" ]; then
  echo "== operator view: rviz with the behavior panel on a live executor (Ctrl+C to stop) =="
  roslaunch launch/operator.launch executor:=true
fi
