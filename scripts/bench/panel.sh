#!/usr/bin/env bash
# ./bench.sh panel: UI-thread cost of one sync update of the behavior panel for a 500-node tree
# (target: at most 5 ms), with automatic execution changing leaf statuses every snapshot and the 3D
# scene's markers on. Two trees: Wait leaves only (make_bench_tree), and a scene tree where 3 of
# every 8 leaves carry a pose goal, footsteps or a screw axis (the panel's test node types).
set -eo pipefail
source "$(dirname "$0")/private_ros.sh"
rosrun behavior_core make_bench_tree "$dir" 500
rosrun behavior_core behavior_executor __name:=panel_bench_executor _behaviors_dir:="$dir" _behavior:=Bench.json > "$dir/executor.log" 2>&1 &
rosrun rviz_behavior_panel panel_benchmark /panel_bench_executor 5

# The scene tree: groups of a walk (4 steps), a hand pose, a screw and five waits.
/usr/bin/python3 - "$dir/Scene.json" 500 <<'PY'
import json, sys
path, nodes = sys.argv[1], int(sys.argv[2])
root, made, group = {"type": "Sequence", "name": "Scene bench", "children": []}, 1, None
for i in range(10 ** 6):
    if made >= nodes:
        break
    if i % 9 == 0:
        group = {"type": "Sequence", "name": "Group %d" % (i // 9), "children": []}
        root["children"].append(group)
    else:
        k, name = i % 9, "Leaf %d" % i
        if k == 1:
            leaf = {"type": "panel_test_nodes/Walk", "name": name, "duration": 0.05, "parentFrame": "world",
                    "footsteps": [{"side": "left" if s % 2 == 0 else "right", "x": 0.3 * s, "y": 0.1 if s % 2 == 0 else -0.1,
                                   "z": 0, "yawDeg": 0} for s in range(4)]}
        elif k == 2:
            leaf = {"type": "panel_test_nodes/HandPose", "name": name, "duration": 0.05, "side": "left", "parentFrame": "world",
                    "x": 0.5, "y": 0.2, "z": 1.0, "rollDeg": 0, "pitchDeg": 0, "yawDeg": i % 90}
        elif k == 3:
            leaf = {"type": "panel_test_nodes/Screw", "name": name, "duration": 0.05, "side": "right", "objectFrame": "world",
                    "screwAxisPose": [0.6, 0, 1, 0, 0, 0], "translation": 0.05, "rotationDeg": -60}
        else:
            leaf = {"type": "Wait", "name": name, "duration": 0.05}
        group["children"].append(leaf)
    made += 1
json.dump(root, open(path, "w"), indent=1)
PY
export ROS_PACKAGE_PATH="$(rospack find rviz_behavior_panel)/test/fixture:$ROS_PACKAGE_PATH"
rosrun behavior_core behavior_executor __name:=panel_scene_bench_executor _behaviors_dir:="$dir" _behavior:=Scene.json > "$dir/scene_executor.log" 2>&1 &
rosrun rviz_behavior_panel panel_benchmark /panel_scene_bench_executor 5 | sed 's/^BENCH panel_/BENCH panel_scene_tree_/'
