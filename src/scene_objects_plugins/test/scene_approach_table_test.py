#!/usr/bin/env python3
"""Rostest: the behavior scene's ApproachTable frame against the simulator's ground truth (read here,
by the test, never by the scene). The table's near edge is the one of its four whose outward normal
faces the robot; for each of ~samples publications of ~frame in world it measures the origin's
distance from that edge line on the floor, its height above the floor, and the angle between the
frame's x axis and the edge's inward normal, and requires the largest to be within the tolerances.
~table (name), ~length and ~width (m, along the table's x and y). Waits on conditions with a
wall-clock ~timeout, never sleeps.
"""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from behavior_msgs.msg import SimObjectStateArray
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


class SceneApproachTable(unittest.TestCase):
    def setUp(self):
        self.frame = rospy.get_param("~frame", "scene/table")
        self.table = rospy.get_param("~table", "table_a")
        self.length = rospy.get_param("~length", 1.2)
        self.width = rospy.get_param("~width", 0.7)
        self.samples = rospy.get_param("~samples", 20)
        self.timeout = rospy.get_param("~timeout", 180.0)
        self.cond = threading.Condition()
        self.table_pose = None
        self.robot = None
        self.errors = []  # (distance from the edge line, height, yaw error in deg)
        self.status = ""
        rospy.Subscriber("/sim/ground_truth/objects", SimObjectStateArray, self.on_truth, queue_size=5)
        rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=50)
        rospy.Subscriber("/behavior_executor/scene/status", String, self.on_status, queue_size=2)

    def on_truth(self, message):
        with self.cond:
            for state in message.objects:
                if state.name == self.table:
                    self.table_pose = state.pose
                elif state.name == "robot":
                    self.robot = state.pose.position

    def on_status(self, message):
        with self.cond:
            self.status = message.data

    def near_edge(self):
        """(point on the edge, inward normal) of the edge facing the robot, on the floor plane."""
        p, yaw = self.table_pose.position, yaw_of(self.table_pose.orientation)
        best = None
        for axis, half in ((0.0, self.length / 2), (math.pi / 2, self.width / 2)):
            for sign in (1.0, -1.0):
                nx, ny = sign * math.cos(yaw + axis), sign * math.sin(yaw + axis)  # outward
                ex, ey = p.x + half * nx, p.y + half * ny
                toward = (self.robot.x - ex) * nx + (self.robot.y - ey) * ny
                if best is None or toward > best[0]:
                    best = (toward, (ex, ey), (-nx, -ny))
        return best[1], best[2]

    def on_tf(self, message):
        with self.cond:
            if self.table_pose is None or self.robot is None:
                return
            for transform in message.transforms:
                if transform.child_frame_id != self.frame or transform.header.frame_id != "world":
                    continue
                (ex, ey), (nx, ny) = self.near_edge()
                t = transform.transform.translation
                distance = (t.x - ex) * nx + (t.y - ey) * ny
                yaw_error = wrap(yaw_of(transform.transform.rotation) - math.atan2(ny, nx))
                self.errors.append((distance, t.z, math.degrees(yaw_error)))
            self.cond.notify_all()

    def test_approach_frame_matches_the_table_edge(self):
        deadline = time.monotonic() + self.timeout
        with self.cond:
            while len(self.errors) < self.samples and time.monotonic() < deadline and not rospy.is_shutdown():
                self.cond.wait(timeout=min(1.0, max(0.0, deadline - time.monotonic())))
            self.assertGreaterEqual(len(self.errors), self.samples, "after %.0f s: %d samples of %s; scene status:\n%s"
                                    % (self.timeout, len(self.errors), self.frame, self.status))
            errors = self.errors[: self.samples]
        distance = max(abs(d) for d, _, _ in errors)
        height = max(abs(z) for _, z, _ in errors)
        yaw = max(abs(a) for _, _, a in errors)
        print("%s vs %s's near edge over %d publications: edge distance mean %+.4f m, max %.4f m; height max %.4f m; "
              "yaw mean %+.2f deg, max %.2f deg" % (self.frame, self.table, len(errors),
                                                     sum(d for d, _, _ in errors) / len(errors), distance, height,
                                                     sum(a for _, _, a in errors) / len(errors), yaw))
        self.assertLessEqual(distance, rospy.get_param("~position_tolerance", 0.02))
        self.assertLessEqual(height, rospy.get_param("~position_tolerance", 0.02))
        self.assertLessEqual(yaw, rospy.get_param("~yaw_tolerance_deg", 2.0))


if __name__ == "__main__":
    rospy.init_node("scene_approach_table_test")
    rostest.rosrun("scene_objects_plugins", "scene_approach_table", SceneApproachTable, sys.argv)
