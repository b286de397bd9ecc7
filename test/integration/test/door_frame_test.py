#!/usr/bin/env python3
"""Rostest: the DoorFrame scene object on the simulator, the door closed. Once scene/door_frame is
ready, its summary on the scene's state must name the door's kind (~opens: push or pull) and
~hinge_side, and over ~samples new stamps scene/door_frame must lie, in the simulator's door frame
(ground truth: the doorway's middle on the floor, +x through it away from the robot), on the posts'
near faces (x = -frame_depth / 2) at the doorway's middle within ~position_tolerance, with its x
through the doorway within ~yaw_tolerance_deg. Waits on conditions with a wall-clock timeout."""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from behavior_msgs.msg import SceneState, SimObjectStateArray

FRAME_DEPTH = 0.14  # m, the simulator's door posts (bullet_sim door.h)


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class DoorFrame(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.door, self.summary = None, None
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        rospy.Subscriber("/sim/ground_truth/objects", SimObjectStateArray, self.on_truth, queue_size=2)
        rospy.Subscriber("/behavior_executor/scene/state", SceneState, self.on_scene, queue_size=2)

    def on_truth(self, message):
        with self.lock:
            self.door = next((o for o in message.objects if o.type == "door"), self.door)

    def on_scene(self, message):
        with self.lock:
            for o in message.objects:
                if o.name == "door_frame":
                    self.summary = o.summary if o.ready else None

    def wait(self, what, condition, timeout):
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown():
            value = condition()
            if value:
                return value
            if time.monotonic() > deadline:
                self.fail("timed out after %.0f s waiting for %s" % (timeout, what))
            time.sleep(0.05)

    def test_the_doorway_frame_and_the_doors_kind(self):
        opens, side = rospy.get_param("~opens"), rospy.get_param("~hinge_side")
        tolerance = rospy.get_param("~position_tolerance")
        yaw_tolerance = rospy.get_param("~yaw_tolerance_deg")
        summary = self.wait("scene/door_frame to be ready", lambda: self.summary, 150.0)
        rospy.loginfo("door_frame: %s", summary)
        self.assertTrue(summary.startswith("%s door, hinge on the %s" % (opens, side)), summary)
        with self.lock:
            pose = self.door.pose
        yaw = yaw_of(pose.orientation)
        c, s = math.cos(yaw), math.sin(yaw)
        stamps, worst = set(), (0.0, 0.0, 0.0)
        while len(stamps) < rospy.get_param("~samples"):
            t = self.wait("a new scene/door_frame", lambda: self.lookup(stamps), 30.0)
            stamps.add(t.header.stamp)
            dx, dy = t.transform.translation.x - pose.position.x, t.transform.translation.y - pose.position.y
            x, y = c * dx + s * dy, -s * dx + c * dy  # in the door's frame
            yaw_error = math.degrees(math.remainder(yaw_of(t.transform.rotation) - yaw, 2 * math.pi))
            rospy.loginfo("door_frame: x %+.3f (near face %+.3f), y %+.3f, yaw %+.1f deg", x, -FRAME_DEPTH / 2, y,
                          yaw_error)
            worst = tuple(max(a, b) for a, b in zip(worst, (abs(x + FRAME_DEPTH / 2), abs(y), abs(yaw_error))))
        rospy.loginfo("door_frame: worst of %d: x %.3f m, y %.3f m, yaw %.1f deg", len(stamps), *worst)
        self.assertLessEqual(worst[0], tolerance)
        self.assertLessEqual(worst[1], tolerance)
        self.assertLessEqual(worst[2], yaw_tolerance)

    def lookup(self, seen):
        try:
            t = self.buffer.lookup_transform("world", "scene/door_frame", rospy.Time(0))
        except tf2_ros.TransformException:
            return None
        return t if t.header.stamp not in seen else None


if __name__ == "__main__":
    rospy.init_node("door_frame_test")
    rostest.rosrun("integration_tests", "door_frame", DoorFrame, sys.argv)
