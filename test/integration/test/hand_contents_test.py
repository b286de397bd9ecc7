#!/usr/bin/env python3
"""The hand-contents check on the simulator: after the perceived pick of the yellow ball, a
shape-contains check in the hand's own frame tells its color. Asserts that the ball is in the right
hand (ground truth), that "Blue ball in the right hand" failed on the mean color with enough points
inside the sphere, that "Yellow ball in the right hand" then passed with a yellow mean hue, and that
the robot stood throughout."""
import re
import sys
import unittest

import rospy
import rostest
from behavior_run_watch import MIN_PELVIS_HEIGHT, BehaviorRunWatch
from fault_test_support import LeafLogs, leaf_status, wait

REPORT = re.compile(r"(\d+) points in the sphere .*mean HSV \((\d+), (\d+), (\d+)\)")


class HandContents(unittest.TestCase):
    @staticmethod
    def report(leaves, node_id):
        """The check's counts and mean color from its log, or None before it logged them."""
        for line in reversed(leaves.logs.get(node_id, [])):
            found = REPORT.search(line)
            if found:
                return [int(value) for value in found.groups()], line
        return None

    def test_the_check_in_the_hand_frame_tells_the_held_balls_color(self):
        watch = BehaviorRunWatch()
        leaves = LeafLogs()
        yellow, blue = "Yellow ball in the right hand", "Blue ball in the right hand"
        wait(lambda: rospy.get_time() > 0.5, 90.0, "the sim clock")
        wait(lambda: watch.finished or leaf_status(yellow)["hasFailed"], 240.0, "the behavior to finish")
        self.assertGreater(watch.min_pelvis, MIN_PELVIS_HEIGHT, "the robot fell")
        with watch.lock:
            ball = watch.objects["ball_1"]
        self.assertEqual(ball.held_by, "right", "the right hand does not hold the ball")
        ids = {name: leaf_status(name)["id"] for name in (blue, yellow)}
        wait(lambda: all(self.report(leaves, node_id) for node_id in ids.values()), 10.0, "both checks' log lines")
        (points, hue, saturation, value), line = self.report(leaves, ids[blue])
        rospy.loginfo("hand_contents: blue check: %s", line)
        self.assertTrue(leaf_status(blue)["hasFailed"], line)
        self.assertGreaterEqual(points, 30, line)
        self.assertIn("mean color outside the HSV range", line)
        (points, hue, saturation, value), line = self.report(leaves, ids[yellow])
        rospy.loginfo("hand_contents: yellow check: %s", line)
        self.assertFalse(leaf_status(yellow)["hasFailed"], line)
        self.assertGreaterEqual(points, 30, line)
        self.assertTrue(20 <= hue <= 32 and saturation >= 120, line)
        self.assertTrue(watch.finished, "the behavior did not run to its end")


if __name__ == "__main__":
    rospy.init_node("hand_contents_test")
    rostest.rosrun("integration_tests", "hand_contents", HandContents, sys.argv)
