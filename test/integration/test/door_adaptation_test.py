#!/usr/bin/env python3
"""Integration test: a right pull door behavior becomes a left one on a running executor, by the
robot's mirror and at most ~max_field_edits field edits from behavior_cli, and then opens the
left door (~door, ~min_open_deg) without a fall. The count and the time come from the robot's
edit log (behavior_cli authoring-report), not from this script's own bookkeeping."""
import math
import re
import subprocess
import sys
import time
import unittest

import rospy
import rostest
from behavior_run_watch import BehaviorRunWatch

OPERATOR = "adaptation_test"


def cli(*args, check=True):
    result = subprocess.run(["rosrun", "behavior_core", "behavior_cli", "--operator", OPERATOR] + list(args),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=60)
    if check and result.returncode != 0:
        raise AssertionError("behavior_cli %s: %s" % (" ".join(args), result.stdout))
    return result.stdout


class DoorAdaptation(unittest.TestCase):
    def test_right_pull_door_becomes_left_by_counted_live_edits(self):
        door = rospy.get_param("~door", "door")
        minimum = rospy.get_param("~min_open_deg", 30.0)
        max_field_edits = rospy.get_param("~max_field_edits", 5)
        opened = [0.0]

        def on_objects(objects):
            state = objects.get(door)
            if state is not None:
                hinge = dict(zip(state.joint_name, state.joint_position)).get("hinge", 0.0)
                opened[0] = max(opened[0], math.degrees(hinge))

        watch = BehaviorRunWatch()
        watch.object_callbacks.append(on_objects)
        started = time.time() - 1.0
        status = cli("status")
        self.assertIn("RightPullDoor.json", status)
        cli("mirror", "Open right-hinged pull door")
        tree = cli("tree")
        self.assertIn("Open left-hinged pull door", tree, tree)
        cli("auto", "on")
        self.assertIsNone(watch.wait_until(240.0, lambda: (
            opened[0] >= minimum and watch.finished, None, "door opened %.1f deg of %.1f" % (opened[0], minimum))))

        report = cli("authoring-report", "--since", "%.0f" % started)
        rospy.loginfo("door_adaptation: authoring report\n%s", report)
        kinds = dict(re.findall(r"(\w+)=(\d+)", re.search(r"by kind:(.*)", report).group(1)))
        self.assertEqual(kinds.get("mirror"), "1", report)
        self.assertLessEqual(int(kinds.get("field", "0")), max_field_edits, report)
        self.assertIn("by operator: %s=" % OPERATOR, report)
        self.assertIn("automatic runs: 1 succeeded", report)
        self.assertRegex(report, r"first success after the first edit: \d+ s")


if __name__ == "__main__":
    rospy.init_node("door_adaptation_test")
    rostest.rosrun("integration_tests", "door_adaptation", DoorAdaptation, sys.argv)
