#!/usr/bin/env python3
"""Integration test: the executor runs a door behavior through the action nodes, the whole-body
controller and the simulator, all real. Passes when the door's hinge has reached ~min_open_deg and
the behavior has run to its end without a failed leaf, the robot up all the while. Ground truth is
read here, by the test, never by the behavior.

~door (name in the world), ~min_open_deg, ~timeout (s of wall time), ~behavior (file under
~behaviors_dir) and optionally ~mirror_of: the file ~behavior must equal, byte for byte, once
mirrored by behavior_tool.
"""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest
from behavior_run_watch import BehaviorRunWatch


class DoorOpening(unittest.TestCase):
    def setUp(self):
        self.max_open_deg = 0.0
        self.door = rospy.get_param("~door", "door")

    def on_objects(self, objects):  # under the watch's lock
        state = objects.get(self.door)
        if state is not None:
            hinge = dict(zip(state.joint_name, state.joint_position)).get("hinge", 0.0)
            self.max_open_deg = max(self.max_open_deg, math.degrees(hinge))

    def test_mirrored_file_is_the_mirror(self):
        original = rospy.get_param("~mirror_of", "")
        if not original:
            return
        root = rospy.get_param("~behaviors_dir")
        with tempfile.TemporaryDirectory(dir=root) as scratch:
            out = os.path.join(scratch, "Mirrored.json")
            subprocess.run(["rosrun", "behavior_core", "behavior_tool", "--root", root, "mirror",
                            os.path.join(root, original), out], check=True)
            with open(out, "rb") as mirrored, open(os.path.join(root, rospy.get_param("~behavior")), "rb") as committed:
                self.assertEqual(mirrored.read(), committed.read(),
                                 "the committed file is not behavior_tool's mirror of " + original)

    def test_door_opens(self):
        minimum = rospy.get_param("~min_open_deg", 30.0)
        deadline = rospy.get_param("~timeout", 240.0)
        watch = BehaviorRunWatch()
        watch.object_callbacks.append(self.on_objects)
        self.assertIsNone(watch.wait_until(deadline, lambda: (
            self.max_open_deg >= minimum and watch.finished, None,
            "door opened %.1f deg of %.1f" % (self.max_open_deg, minimum))))


if __name__ == "__main__":
    rospy.init_node("door_opening_test")
    rostest.rosrun("integration_tests", "door_opening", DoorOpening, sys.argv)
