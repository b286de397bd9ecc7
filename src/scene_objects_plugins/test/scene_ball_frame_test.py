#!/usr/bin/env python3
"""Rostest: the behavior scene's frames of a ball, fed by the simulated head camera, against the
simulator's ground truth (read here, by the test, never by the scene). For each frame in ~frames
({frame: tolerance in m}) it takes ~samples publications (each a new perception stamp), measures
the distance from each to the nearest ground-truth ball center, and requires the largest to be
within the tolerance and every sample to be of the same ball; with ~balls (a list per frame of the
balls it may be on, e.g. those of one color) that ball must be one of them. It also requires the
frames in ~also_published (default: the composite scene/ball_approach) to be published. Waits on
conditions with a wall-clock ~timeout, never sleeps.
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


class SceneBallFrame(unittest.TestCase):
    def setUp(self):
        self.frames = dict(zip(rospy.get_param("~frames", ["scene/ball"]), rospy.get_param("~tolerances", [0.03])))
        self.allowed = dict(zip(self.frames, rospy.get_param("~balls", [[] for _ in self.frames])))
        self.also_published = rospy.get_param("~also_published", ["scene/ball_approach"])
        self.samples = rospy.get_param("~samples", 30)
        self.timeout = rospy.get_param("~timeout", 180.0)
        self.cond = threading.Condition()
        self.balls = {}  # name -> (x, y, z), latest ground truth
        self.errors = {frame: [] for frame in self.frames}  # (error, ball, stamp)
        self.seen = set()  # every scene/ frame published
        self.status = ""
        rospy.Subscriber("/sim/ground_truth/objects", SimObjectStateArray, self.on_truth, queue_size=5)
        rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=50)
        rospy.Subscriber("/behavior_executor/scene/status", String, self.on_status, queue_size=2)

    def on_truth(self, message):
        with self.cond:
            for state in message.objects:
                if state.type == "ball":
                    p = state.pose.position
                    self.balls[state.name] = (p.x, p.y, p.z)

    def on_status(self, message):
        with self.cond:
            self.status = message.data

    def on_tf(self, message):
        with self.cond:
            for transform in message.transforms:
                frame = transform.child_frame_id
                if not frame.startswith("scene/"):
                    continue
                self.seen.add(frame)
                if frame not in self.errors or not self.balls or transform.header.frame_id != "world":
                    continue
                t = transform.transform.translation
                name, error = min(((n, math.dist((t.x, t.y, t.z), p)) for n, p in self.balls.items()),
                                  key=lambda item: item[1])
                self.errors[frame].append((error, name, transform.header.stamp.to_sec()))
            self.cond.notify_all()

    def enough(self):
        return (all(len(e) >= self.samples for e in self.errors.values())
                and all(frame in self.seen for frame in self.also_published))

    def test_ball_frames_match_ground_truth(self):
        deadline = time.monotonic() + self.timeout
        with self.cond:
            while not self.enough() and time.monotonic() < deadline and not rospy.is_shutdown():
                self.cond.wait(timeout=min(1.0, max(0.0, deadline - time.monotonic())))
            counts = {frame: len(e) for frame, e in self.errors.items()}
            self.assertTrue(self.enough(), "after %.0f s: samples %s, scene frames seen %s; scene status:\n%s"
                            % (self.timeout, counts, sorted(self.seen), self.status))
            for frame, tolerance in self.frames.items():
                samples = self.errors[frame][: self.samples]
                errors = [e for e, _, _ in samples]
                names = sorted({n for _, n, _ in samples})
                stamps = [s for _, _, s in samples]
                rospy.loginfo("%s vs ground truth over %d perceptions (%.1f s): mean %.4f m, max %.4f m, ball %s",
                              frame, len(errors), stamps[-1] - stamps[0], sum(errors) / len(errors), max(errors),
                              ", ".join(names))
                print("%s: mean error %.4f m, max %.4f m (tolerance %.3f m), ball %s"
                      % (frame, sum(errors) / len(errors), max(errors), tolerance, ", ".join(names)))
                self.assertEqual(len(names), 1, "%s jumped between balls: %s" % (frame, names))
                if self.allowed[frame]:
                    self.assertIn(names[0], self.allowed[frame], "%s is on %s, not one of %s"
                                  % (frame, names[0], self.allowed[frame]))
                self.assertLessEqual(max(errors), tolerance, "%s is %.3f m from %s" % (frame, max(errors), names[0]))
                self.assertTrue(all(b > a for a, b in zip(stamps, stamps[1:])), "%s re-sent a stamp" % frame)


if __name__ == "__main__":
    rospy.init_node("scene_ball_frame_test")
    rostest.rosrun("scene_objects_plugins", "scene_ball_frame", SceneBallFrame, sys.argv)
