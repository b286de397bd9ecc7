#!/usr/bin/env python3
"""Preview mode on the simulator. Asserts that the ghost (preview/<link> on tf) follows the robot
while nothing is previewed; that with preview on, a walk and an arm action run to their end on the
kinematic preview, the ghost's pelvis walking ahead and its right palm moving, while the simulated
robot stands where it stood (ground truth) with its arm still; that switching preview off in the
middle of a previewed walk halts it, turns automatic execution off, returns the ghost to the robot
and moves nothing; and that with preview off the same behavior walks the robot itself."""
import json
import sys
import time
import unittest

import numpy
import rospy
import rostest
import tf2_ros
from behavior_run_watch import BehaviorRunWatch
from fault_test_support import cli, wait

WALK = 0.8  # m, "Walk ahead" in WalkAndReach.json


class Frames:
    def __init__(self):
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)

    def position(self, frame, parent="world"):
        try:
            t = self.buffer.lookup_transform(parent, frame, rospy.Time(0)).transform.translation
        except tf2_ros.TransformException:
            return None
        return numpy.array([t.x, t.y, t.z])

    def distance(self, a, b, parent="world"):
        pa, pb = self.position(a, parent), self.position(b, parent)
        return None if pa is None or pb is None else float(numpy.linalg.norm(pa - pb))


def status():
    return json.loads(cli("status"))


def robot_position(watch):
    with watch.lock:
        state = watch.objects.get("robot")
    if state is None:
        return None
    p = state.pose.position
    return numpy.array([p.x, p.y, p.z])


class PreviewMode(unittest.TestCase):
    def setUp(self):
        self.watch = BehaviorRunWatch()
        self.frames = Frames()
        wait(lambda: rospy.get_time() > 1.0, 90.0, "the sim clock")
        wait(lambda: robot_position(self.watch) is not None, 30.0, "the robot's ground truth")
        wait(lambda: self.ghost_at_robot(0.01), 30.0, "the ghost to follow the robot")

    def ghost_at_robot(self, tolerance):
        d = self.frames.distance("preview/pelvis", "pelvis")
        return d is not None and d < tolerance

    def robot_moved(self, start):
        return float(numpy.linalg.norm((robot_position(self.watch) - start)[:2]))

    def palm_in_pelvis(self, prefix=""):
        return self.frames.position(prefix + "right_palm_frame", prefix + "pelvis")

    def test_preview_moves_the_ghost_and_never_the_robot(self):
        start = robot_position(self.watch)
        robot_palm = self.palm_in_pelvis()
        ghost_start = self.frames.position("preview/pelvis")

        # Preview on, then off in the middle of the previewed walk.
        cli("preview", "on")
        self.assertTrue(status()["previewMode"])
        cli("auto", "on")
        wait(lambda: self.frames.distance("preview/pelvis", "pelvis") > 0.15, 60.0, "the ghost to walk")
        cli("preview", "off")
        wait(lambda: not status()["automaticExecution"], 10.0, "automatic execution to stop with the preview")
        wait(lambda: self.ghost_at_robot(0.01), 10.0, "the ghost back at the robot")
        settle = rospy.get_time()
        wait(lambda: rospy.get_time() > settle + 2.0, 30.0, "2 s of sim time")
        self.assertLess(self.robot_moved(start), 0.02, "switching preview off moved the robot")
        self.assertIsNone(self.watch.problem())

        # The whole behavior on the preview.
        cli("preview", "on")
        cli("next", "0")
        cli("auto", "on")
        wait(lambda: self.watch.finished and not status()["automaticExecution"], 120.0, "the previewed behavior")
        self.assertIsNone(self.watch.problem())
        ghost_walked = self.frames.position("preview/pelvis") - ghost_start
        rospy.loginfo("preview_mode: the ghost walked %.3f m ahead, %.3f m aside; the robot moved %.3f m",
                      ghost_walked[0], ghost_walked[1], self.robot_moved(start))
        self.assertGreater(ghost_walked[0], WALK - 0.15)
        self.assertLess(abs(ghost_walked[1]), 0.1)
        ghost_palm_moved = float(numpy.linalg.norm(self.palm_in_pelvis("preview/") - robot_palm))
        self.assertGreater(ghost_palm_moved, 0.05, "the ghost's arm did not move")
        self.assertLess(self.robot_moved(start), 0.02, "the previewed behavior moved the robot")
        self.assertLess(float(numpy.linalg.norm(self.palm_in_pelvis() - robot_palm)), 0.02, "the robot's arm moved")

        # Preview off: the same behavior walks the robot itself.
        cli("preview", "off")
        wait(lambda: self.ghost_at_robot(0.01), 10.0, "the ghost back at the robot")
        cli("next", "0")
        cli("auto", "on")
        wait(lambda: self.watch.finished and not status()["automaticExecution"], 150.0, "the behavior on the robot")
        self.assertIsNone(self.watch.problem())
        rospy.loginfo("preview_mode: the robot walked %.3f m", self.robot_moved(start))
        self.assertGreater(self.robot_moved(start), WALK - 0.15)


if __name__ == "__main__":
    rospy.init_node("preview_mode_test")
    rostest.rosrun("integration_tests", "preview_mode", PreviewMode, sys.argv)
