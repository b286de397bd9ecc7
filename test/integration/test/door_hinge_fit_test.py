#!/usr/bin/env python3
"""Rostest: the live Door's hinge fit (Ceres) while the door swings, on the real simulator. Once
scene/door is set up (the behavior looks at the lever; the door stays live), the test turns the
lever and pulls the panel open through /sim/apply_wrench, as a hand would, and while the door
opens and closes again samples the simulator's hinge angle (ground truth, read only here) and the
Door's parts through tf2: the yaw of scene/door/leaf in scene/door/hinge_axis (the open angle) must
follow the true angle within ~angle_tolerance_deg wherever the door is open ~min_open_deg or more,
and scene/door/hinge_axis must lie within ~axis_tolerance of the true hinge axis (~truth_hinge_frame,
level distance). With ~door_frame (a DoorFrame object's name), its summary on the scene's state must
say ~opens ("pull") and, wherever the door is open ~min_frame_open_deg or more, "open N deg" with N
within ~frame_angle_tolerance_deg of the true angle. Waits on conditions with a wall-clock ~timeout,
never sleeps."""
import math
import re
import sys
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from behavior_msgs.msg import SceneState, SimObjectStateArray
from behavior_msgs.srv import SimApplyWrench, SimApplyWrenchRequest
from geometry_msgs.msg import Point, Vector3, Wrench


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class DoorHingeFit(unittest.TestCase):
    def setUp(self):
        self.timeout = rospy.get_param("~timeout", 120.0)
        self.door = rospy.get_param("~door", "door")
        self.cond = threading.Condition()
        self.truth = None
        self.history = []  # (stamp s, |hinge angle| rad), the last 30 s
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        rospy.Subscriber("/sim/ground_truth/objects", SimObjectStateArray, self.on_truth, queue_size=2)
        self.door_frame = rospy.get_param("~door_frame", "")
        self.frame_summaries = []  # (perception stamp s, DoorFrame summary)
        if self.door_frame:
            rospy.Subscriber("/behavior_executor/scene/state", SceneState, self.on_scene, queue_size=5)
        rospy.wait_for_service("/sim/apply_wrench", self.timeout)
        self.wrench = rospy.ServiceProxy("/sim/apply_wrench", SimApplyWrench)

    def on_truth(self, message):
        with self.cond:
            self.truth = next((o for o in message.objects if o.name == self.door), None)
            if self.truth is not None and self.truth.joint_position:
                self.history.append((message.header.stamp.to_sec(), abs(self.truth.joint_position[0])))
                del self.history[:-3000]
            self.cond.notify_all()

    def on_scene(self, message):
        with self.cond:
            for o in message.objects:
                if o.name == self.door_frame and o.ready and o.age >= 0.0:
                    self.frame_summaries.append((message.header.stamp.to_sec() - o.age, o.summary))

    def check_door_frame(self):
        """The DoorFrame's kind and open angle against the true angle when its cloud was taken."""
        opens = rospy.get_param("~opens", "pull")
        min_open = rospy.get_param("~min_frame_open_deg", 15.0)
        with self.cond:
            samples = [(self.truth_at(t), summary) for t, summary in self.frame_summaries]
        errors = []
        for truth, summary in samples:
            if truth is None:
                continue
            self.assertTrue(summary.startswith(opens + " door"), summary)
            found = re.search(r"open (\d+) deg", summary)
            if math.degrees(truth) >= min_open:
                self.assertIsNotNone(found, "the door is open %.0f deg: %s" % (math.degrees(truth), summary))
                errors.append(abs(float(found.group(1)) - math.degrees(truth)))
        self.assertTrue(errors, "no DoorFrame summary while the door was open %.0f deg or more" % min_open)
        print("door frame: %d summaries, %d open %.0f deg or more: angle error mean %.1f, max %.1f deg"
              % (len(samples), len(errors), min_open, sum(errors) / len(errors), max(errors)))
        self.assertLessEqual(max(errors), rospy.get_param("~frame_angle_tolerance_deg", 6.0))

    def truth_at(self, stamp):  # under the lock: the true angle when the image was taken
        before = [h for h in self.history if h[0] <= stamp]
        return before[-1][1] if before else None

    def lookup(self, target, source):
        try:
            return self.buffer.lookup_transform(target, source, rospy.Time(0))
        except tf2_ros.TransformException:
            return None

    def wait_for(self, what, condition, timeout=None):
        deadline = time.monotonic() + (timeout or self.timeout)
        with self.cond:
            while True:
                value = condition()
                if value:
                    return value
                left = deadline - time.monotonic()
                if left <= 0 or rospy.is_shutdown():
                    self.fail("timed out waiting for %s" % what)
                self.cond.wait(min(left, 0.1))

    def push(self, body, force, torque, point, duration):
        """A world-frame wrench from door-frame vectors (the door frame: x out of the pull side)."""
        pose = self.truth.pose
        yaw = yaw_of(pose.orientation)
        c, s = math.cos(yaw), math.sin(yaw)
        rotate = lambda v: (c * v[0] - s * v[1], s * v[0] + c * v[1], v[2])
        f, t, p = rotate(force), rotate(torque), rotate(point or (0.0, 0.0, 0.0))
        request = SimApplyWrenchRequest(body="%s/%s" % (self.door, body), wrench=Wrench(Vector3(*f), Vector3(*t)),
                                        point=Point(pose.position.x + p[0], pose.position.y + p[1],
                                                    pose.position.z + p[2]),
                                        at_center_of_mass=point is None, duration=duration)
        reply = self.wrench(request)
        self.assertTrue(reply.success, reply.message)

    def test_the_open_angle_follows_the_swinging_door(self):
        frame = "scene/" + self.door
        self.wait_for("%s and the door's ground truth" % frame,
                      lambda: self.truth is not None and self.lookup("world", frame) is not None)
        latch_y = rospy.get_param("~latch_y", 0.3)  # door frame: the latch edge's side
        # The lever turned down past the latch, then the panel pulled by its latch edge.
        self.push("lever", (0.0, 0.0, 0.0), (3.0, 0.0, 0.0), None, 2.0)
        opened_from = rospy.Time.now()
        self.push("panel", (-rospy.get_param("~pull", 25.0), 0.0, 0.0), (0.0, 0.0, 0.0),
                  (-0.05, latch_y, 1.0), rospy.get_param("~pull_duration", 0.8))
        min_open = math.radians(rospy.get_param("~min_open_deg", 8.0))
        samples, widest, seen_axis = [], 0.0, None
        deadline = time.monotonic() + rospy.get_param("~swing_time", 20.0)
        last_stamp = None
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.cond:
                self.cond.wait(0.1)
                now = self.history[-1][1] if self.history else 0.0
            widest = max(widest, now)
            if widest > min_open and now < 0.3 * min_open and samples:
                break  # swung back shut
            # The leaf's transform is stamped with the image it came from: the true angle then.
            leaf = self.buffer.lookup_transform(frame + "/hinge_axis", frame + "/leaf", rospy.Time(0)) \
                if self.buffer.can_transform(frame + "/hinge_axis", frame + "/leaf", rospy.Time(0)) else None
            if leaf is None or leaf.header.stamp == last_stamp:
                continue
            last_stamp = leaf.header.stamp
            seen_axis = self.lookup(rospy.get_param("~truth_hinge_frame", "door_hinge"), frame + "/hinge_axis")
            with self.cond:
                truth = self.truth_at(leaf.header.stamp.to_sec())
            if truth is not None and truth >= min_open:
                samples.append((math.degrees(truth), math.degrees(abs(yaw_of(leaf.transform.rotation)))))
        self.assertGreater(math.degrees(widest), math.degrees(min_open) + 2.0,
                           "the door opened only %.1f deg (pull harder: ~pull)" % math.degrees(widest))
        self.assertTrue(samples, "no scene/door/leaf while the door was open %.0f deg or more"
                        % math.degrees(min_open))
        errors = [abs(fit - truth) for truth, fit in samples]
        print("open angle: %d samples from %.1f to %.1f deg, error mean %.2f, max %.2f deg (opened %.1f deg)"
              % (len(samples), min(s[0] for s in samples), max(s[0] for s in samples),
                 sum(errors) / len(errors), max(errors), math.degrees(widest)))
        self.assertLessEqual(max(errors), rospy.get_param("~angle_tolerance_deg", 5.0), samples)
        self.assertIsNotNone(seen_axis, "no ground-truth hinge frame")
        a = seen_axis.transform.translation
        level = math.hypot(a.x, a.y)
        print("hinge_axis from the true axis: %.3f m level (x %+.3f y %+.3f)" % (level, a.x, a.y))
        self.assertLessEqual(level, rospy.get_param("~axis_tolerance", 0.03))
        if self.door_frame:
            self.check_door_frame()


if __name__ == "__main__":
    rospy.init_node("door_hinge_fit_test")
    rostest.rosrun("integration_tests", "door_hinge_fit", DoorHingeFit, sys.argv)
