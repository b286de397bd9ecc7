#!/usr/bin/env bash
# Main job: install what is missing, build, and run the main demo.
# Until the simulator exists the main demo is a dry run of the example door-like behavior.
set -eo pipefail
source "$(dirname "$0")/scripts/workspace.sh"
ws_install_deps
ws_build
cd "$WS_ROOT"
echo "== dry run of config/behaviors/examples/DoorLike.json (one failure injected to show the retry) =="
rosrun behavior_core behavior_tool dry-run config/behaviors/examples/DoorLike.json --fail "Lever turned:1"
