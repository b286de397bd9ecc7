#!/usr/bin/env python3
"""Rostest: the behavior scene's Door frames against the test-only ground-truth lever frame (built
from the simulator's ground truth, read only by tests). Over ~samples new stamps of ~frame it looks
up ~frame in ~truth_frame through tf2 and requires the position within ~position_tolerance and the
rotation within ~angle_tolerance_deg; the hinge part must lie on the ~hinge_side (+y of the lever
frame is the approaching robot's right) and within ~hinge_tolerance of the ground-truth hinge axis
(~truth_hinge_frame, along the face).
Waits on conditions with a wall-clock ~timeout, never sleeps.
"""
import math
import sys
import time
import unittest

import rospy
import rostest
import tf2_ros
from std_msgs.msg import String


def rotation_angle_deg(q):
    return math.degrees(2.0 * math.acos(min(1.0, abs(q.w))))


class DoorPerception(unittest.TestCase):
    def setUp(self):
        self.truth = rospy.get_param("~truth_frame", "door_lever")
        self.frame = rospy.get_param("~frame", "scene/door")
        self.samples = rospy.get_param("~samples", 20)
        self.timeout = rospy.get_param("~timeout", 180.0)
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.status = ""
        rospy.Subscriber("/behavior_executor/scene/status", String, self.on_status, queue_size=2)

    def on_status(self, message):
        self.status = message.data

    def lookup(self, frame, truth=None):
        try:
            return self.buffer.lookup_transform(truth or self.truth, frame, rospy.Time(0))
        except tf2_ros.TransformException:
            return None

    def test_door_frames_match_the_lever(self):
        deadline = time.monotonic() + self.timeout
        errors, stamps, hinge, hinge_error = [], set(), None, None
        while len(errors) < self.samples and time.monotonic() < deadline and not rospy.is_shutdown():
            t = self.lookup(self.frame)
            if t is not None and t.header.stamp not in stamps:
                stamps.add(t.header.stamp)
                p = t.transform.translation
                errors.append((math.sqrt(p.x ** 2 + p.y ** 2 + p.z ** 2), p.x, p.y, p.z,
                               rotation_angle_deg(t.transform.rotation)))
                hinge = self.lookup(self.frame + "/hinge") or hinge
                hinge_error = self.lookup(self.frame + "/hinge", rospy.get_param("~truth_hinge_frame", "door_hinge"))
            rospy.rostime.wallsleep(0.05)  # polls tf2's buffer: the condition has no callback of its own
        self.assertGreaterEqual(len(errors), self.samples, "after %.0f s: %d samples of %s in %s; scene status:\n%s"
                                % (self.timeout, len(errors), self.frame, self.truth, self.status))
        worst = max(errors)
        angle = max(e[4] for e in errors)
        print("%s vs %s over %d stamps: position mean %.4f m, max %.4f m (worst x %+.3f y %+.3f z %+.3f); "
              "rotation max %.2f deg" % (self.frame, self.truth, len(errors), sum(e[0] for e in errors) / len(errors),
                                         worst[0], worst[1], worst[2], worst[3], angle))
        self.assertLessEqual(worst[0], rospy.get_param("~position_tolerance", 0.02))
        self.assertLessEqual(angle, rospy.get_param("~angle_tolerance_deg", 5.0))
        self.assertIsNotNone(hinge, "no %s/hinge frame" % self.frame)
        h = hinge.transform.translation
        print("%s/hinge in %s: x %+.3f y %+.3f z %+.3f" % (self.frame, self.truth, h.x, h.y, h.z))
        side = "right" if h.y > 0 else "left"
        self.assertEqual(side, rospy.get_param("~hinge_side", "right"))
        self.assertIsNotNone(hinge_error, "no ground-truth hinge frame")
        e = hinge_error.transform.translation
        print("%s/hinge from the hinge axis: along the face %+.3f m, height %+.3f m" % (self.frame, e.y, e.z))
        self.assertLessEqual(abs(e.y), rospy.get_param("~hinge_tolerance", 0.05))


if __name__ == "__main__":
    rospy.init_node("door_perception_test")
    rostest.rosrun("integration_tests", "door_perception", DoorPerception, sys.argv)
