#!/usr/bin/env python3
"""Fault injection: the tf publisher of the frame a running head action is defined in stops mid-motion.
Asserts that the action fails about max_frame_age (1 s of sim time) after the last transform, with "lost mid-action:
frame 'fault_target' is stale" in its log; that a stop for its command reaches the controller; that
automatic execution stops and the robot stands; that the leaf then cannot execute, naming the stale
frame; and that once the frame is published again the behavior runs to its end."""
import sys
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from behavior_msgs.msg import TreeSnapshot, WbcStop
from geometry_msgs.msg import TransformStamped
from behavior_run_watch import BehaviorRunWatch
from fault_test_support import LeafLogs, cli, leaf_status, wait

MAX_FRAME_AGE = 1.0  # s, the executor's ~max_frame_age in fault_tf_frame_missing.test


class TargetPublisher:
    """What a perception node does: world -> fault_target at 20 Hz, while `on`."""

    def __init__(self):
        self.broadcaster = tf2_ros.TransformBroadcaster()
        self.on = True
        self.last_sent = None
        threading.Thread(target=self.run, daemon=True).start()

    def run(self):
        rate = rospy.Rate(20.0)
        try:
            self.publish(rate)
        except rospy.ROSInterruptException:
            pass  # the test is over

    def publish(self, rate):
        while not rospy.is_shutdown():
            if self.on:
                transform = TransformStamped()
                transform.header.stamp = rospy.Time.now()
                transform.header.frame_id = "world"
                transform.child_frame_id = "fault_target"
                transform.transform.rotation.w = 1.0
                self.broadcaster.sendTransform(transform)
                self.last_sent = rospy.get_time()  # sim time, as the frame's age is counted
            rate.sleep()


class TfFrameMissing(unittest.TestCase):
    def test_an_action_whose_frame_goes_stale_stops_and_resumes_when_it_returns(self):
        stops = []
        rospy.Subscriber("/wbc/stop", WbcStop, lambda message: stops.extend(message.command_ids), queue_size=10)
        leaves = LeafLogs()
        watch = BehaviorRunWatch()
        target = TargetPublisher()
        look = "Look down in the target"
        wait(lambda: leaf_status(look).get("canExecute"), 90.0, "'%s' to be able to execute" % look)
        look_id = leaf_status(look)["id"]
        cli("auto", "on")
        wait(lambda: leaves.has(look_id, TreeSnapshot.STATUS_EXECUTING), 30.0, "'%s' to execute" % look)
        time.sleep(1.0)  # mid-motion: the head takes 6 s

        target.on = False
        wait(lambda: leaves.has(look_id, TreeSnapshot.STATUS_FAILED), 10.0, "'%s' to fail" % look)
        # Ages are counted in sim time (the simulator may run slower than real time on a loaded machine).
        detection = rospy.get_time() - target.last_sent
        rospy.loginfo("fault_tf_frame_missing: the action failed %.2f s of sim time after the frame's last transform",
                      detection)
        self.assertGreater(detection, 0.5 * MAX_FRAME_AGE, "failed before the frame could be stale")
        self.assertLess(detection, MAX_FRAME_AGE + 0.6)
        wait(lambda: any("lost mid-action: frame 'fault_target' is stale" in text
                         for text in leaves.logs.get(look_id, [])), 2.0, "the reason in the log")
        wait(lambda: leaves.automatic is False, 2.0, "automatic execution to stop")
        wait(lambda: any(command_id.startswith(look) for command_id in stops), 2.0, "a stop for its command")
        reason = leaf_status(look).get("cannotExecuteReason", "")
        self.assertIn("frame 'fault_target' is stale", reason)
        self.assertGreater(watch.min_pelvis, 0.6, "the robot fell")

        target.on = True
        wait(lambda: leaf_status(look).get("canExecute"), 10.0, "the frame to be fresh again")
        cli("reset-failures")
        cli("next", "0")
        cli("auto", "on")
        wait(lambda: watch.finished and leaves.automatic is False, 60.0, "the behavior to run to its end")
        for name in (look, "Look ahead"):
            self.assertFalse(leaf_status(name).get("hasFailed"), name)
        self.assertGreater(watch.min_pelvis, 0.6, "the robot fell")


if __name__ == "__main__":
    rospy.init_node("fault_tf_frame_missing_test")
    rostest.rosrun("integration_tests", "fault_tf_frame_missing", TfFrameMissing, sys.argv)
