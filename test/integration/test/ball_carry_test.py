#!/usr/bin/env python3
"""Integration test: the executor runs a pick-and-carry behavior through the action nodes, the
whole-body controller and the simulator, all real. Passes when the behavior has run to its end
without a failed leaf, the robot up all the while, and the ball, held by ~hand from the grasp to
the end, has moved at least ~min_distance (m, on the floor plane) from where it lay. Ground truth
is read here, by the test, never by the behavior.

With ~frame (the behavior's perceived ball frame, e.g. scene/ball), its first ~frame_samples
publications in the world frame, all before the grasp, must each lie within ~frame_tolerance (m)
of the ball's center; the test prints their mean and largest error.

~ball (name in the world), ~hand ("right" or "left"), ~min_distance, ~timeout (s of wall time).

The disturbance: with ~knock (m) the ball is moved that far along the world's x on its table (by
/sim/set_object_pose, its velocity zeroed) as the leaf ~knock_at starts, so the hand closes where the
ball no longer is. The behavior must notice and pick it again: the leaves of ~tolerated (a fallback's
try) may fail, and one of them must have, or the knock changed nothing.
"""
import math
import sys
import unittest

import rospy
import rostest
from behavior_msgs.srv import SimSetObjectPose
from behavior_run_watch import BehaviorRunWatch
from tf2_msgs.msg import TFMessage


class BallCarry(unittest.TestCase):
    def setUp(self):
        self.ball = rospy.get_param("~ball", "ball_1")
        self.hand = rospy.get_param("~hand", "right")
        self.start = None      # (x, y) where the ball lay
        self.grasped = False   # the hand has held it
        self.dropped = False   # ... and let go before the end
        self.knock = rospy.get_param("~knock", 0.0)
        self.knock_at = rospy.get_param("~knock_at", "Right hand over ball")
        self.tolerated = rospy.get_param("~tolerated", [])
        self.watch = BehaviorRunWatch(tolerated=self.tolerated)
        self.watch.object_callbacks.append(self.on_objects)
        self.frame = rospy.get_param("~frame", "")
        self.frame_samples = rospy.get_param("~frame_samples", 10)
        self.frame_errors = []  # m, the perceived frame against the ball's center, before the grasp
        if self.frame:
            rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=50)

    def on_tf(self, message):
        with self.watch.lock:
            state = self.watch.objects.get(self.ball)
            if state is None or self.grasped or len(self.frame_errors) >= self.frame_samples:
                return
            for transform in message.transforms:
                if transform.child_frame_id == self.frame and transform.header.frame_id == "world":
                    t, p = transform.transform.translation, state.pose.position
                    self.frame_errors.append(math.dist((t.x, t.y, t.z), (p.x, p.y, p.z)))

    def on_objects(self, objects):  # under the watch's lock
        state = objects.get(self.ball)
        if state is None or self.watch.finished:
            return
        if self.start is None:
            self.start = (state.pose.position.x, state.pose.position.y)
        held = state.held_by == self.hand
        self.dropped = self.dropped or (self.grasped and not held)
        self.grasped = self.grasped or held

    def carried(self):
        state = self.watch.objects.get(self.ball)
        if state is None or self.start is None:
            return 0.0
        return math.hypot(state.pose.position.x - self.start[0], state.pose.position.y - self.start[1])

    def test_ball_is_carried(self):
        minimum = rospy.get_param("~min_distance", 2.0)
        deadline = rospy.get_param("~timeout", 240.0)

        def finished():
            dropped = "the %s hand let go of %s" % (self.hand, self.ball) if self.dropped else None
            return self.watch.finished, dropped, "ball carried %.2f m" % self.carried()

        if self.knock:
            self.knock_ball(deadline, finished)
        self.assertIsNone(self.watch.wait_until(deadline, finished))
        if self.knock:
            failed = self.watch.failed_names()
            self.assertTrue(set(failed) & set(self.tolerated),
                            "the knock changed nothing: none of %s failed (failed: %s)" % (self.tolerated, failed))
            print("knocked %.2f m at '%s'; failed and recovered: %s" % (self.knock, self.knock_at, failed))
        with self.watch.lock:
            self.assertTrue(self.grasped, "the %s hand never held %s" % (self.hand, self.ball))
            state = self.watch.objects[self.ball]
            self.assertEqual(state.held_by, self.hand, "%s is not in the %s hand at the end" % (self.ball, self.hand))
            distance = self.carried()
        rospy.loginfo("ball carried %.3f m", distance)
        self.assertGreaterEqual(distance, minimum, "the ball moved %.2f m of %.2f" % (distance, minimum))
        if self.frame:
            self.check_perceived_frame()

    def knock_ball(self, deadline, finished):
        def reached():
            done, trouble, context = finished()
            return self.watch.timeline.first_start(self.knock_at) is not None, trouble, context

        self.assertIsNone(self.watch.wait_until(deadline, reached), "'%s' never started" % self.knock_at)
        with self.watch.lock:
            pose = self.watch.objects[self.ball].pose
        pose.position.x += self.knock
        rospy.wait_for_service("/sim/set_object_pose", 10.0)
        reply = rospy.ServiceProxy("/sim/set_object_pose", SimSetObjectPose)(name=self.ball, pose=pose)
        self.assertTrue(reply.success, reply.message)

    def check_perceived_frame(self):
        tolerance = rospy.get_param("~frame_tolerance", 0.02)
        with self.watch.lock:
            errors = list(self.frame_errors)
        self.assertTrue(errors, "%s was never published in world before the grasp" % self.frame)
        print("%s vs the center of %s over %d publications before the grasp: mean %.4f m, max %.4f m (tolerance %.3f m)"
              % (self.frame, self.ball, len(errors), sum(errors) / len(errors), max(errors), tolerance))
        self.assertLessEqual(max(errors), tolerance, "%s was %.3f m from %s" % (self.frame, max(errors), self.ball))


if __name__ == "__main__":
    rospy.init_node("ball_carry_test")
    rostest.rosrun("integration_tests", "ball_carry", BallCarry, sys.argv)
