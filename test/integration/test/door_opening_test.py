#!/usr/bin/env python3
"""Integration test: the executor runs a door behavior through the action nodes, the whole-body
controller and the simulator, all real. Passes when the door's hinge has reached ~min_open_deg and
the behavior has run to its end without a failed leaf, the robot up all the while. Ground truth is
read here, by the test, never by the behavior.

~door (name in the world), ~min_open_deg, ~timeout (s of wall time), ~behavior (file under
~behaviors_dir) and optionally ~mirror_of: the file ~behavior must equal, byte for byte, once
mirrored by behavior_tool.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from behavior_msgs.msg import SimObjectStateArray, TreeSnapshot

MIN_PELVIS_HEIGHT = 0.6  # m; below it the robot has fallen


class DoorOpening(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.max_open_deg = 0.0
        self.min_pelvis = None
        self.door = rospy.get_param("~door", "door")
        self.finished = False
        self.names = {}
        self.failed_leaf = None
        rospy.Subscriber("/behavior_executor/tree_state", TreeSnapshot, self.on_tree, queue_size=5)
        rospy.Subscriber("/sim/ground_truth/objects", SimObjectStateArray, self.on_objects, queue_size=5)

    def on_objects(self, message):
        with self.lock:
            for state in message.objects:
                if state.name == self.door:
                    hinge = dict(zip(state.joint_name, state.joint_position)).get("hinge", 0.0)
                    self.max_open_deg = max(self.max_open_deg, math.degrees(hinge))
                elif state.name == "robot":
                    z = state.pose.position.z
                    self.min_pelvis = z if self.min_pelvis is None else min(self.min_pelvis, z)

    def on_tree(self, snapshot):
        with self.lock:
            for payload in snapshot.full_payloads:  # only what changed: names accumulate
                try:
                    self.names[payload.id] = json.loads(payload.definition_json).get("name", "")
                except ValueError:
                    pass
            for node_id, bits in zip(snapshot.ids, snapshot.status_bits):
                if bits & TreeSnapshot.STATUS_FAILED and self.failed_leaf is None:
                    self.failed_leaf = self.names.get(node_id, "#%d" % node_id)
            executing = any(bits & TreeSnapshot.STATUS_EXECUTING for bits in snapshot.status_bits)
            self.finished = snapshot.root_id != 0 and snapshot.next_node_id == 0 and not executing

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
        begin = time.monotonic()
        while time.monotonic() - begin < deadline and not rospy.is_shutdown():
            with self.lock:
                opened, pelvis, finished, failed = self.max_open_deg, self.min_pelvis, self.finished, self.failed_leaf
            self.assertTrue(pelvis is None or pelvis > MIN_PELVIS_HEIGHT, "the robot fell (pelvis at %.2f m)" % (pelvis or 0))
            self.assertIsNone(failed, "leaf '%s' failed (door at %.1f deg)" % (failed, opened))
            if opened >= minimum and finished:
                return
            time.sleep(0.2)
        with self.lock:
            self.fail("in %.0f s the door opened %.1f deg of %.1f; behavior finished: %s" %
                      (deadline, self.max_open_deg, minimum, self.finished))


if __name__ == "__main__":
    rospy.init_node("door_opening_test")
    rostest.rosrun("integration_tests", "door_opening", DoorOpening, sys.argv)
