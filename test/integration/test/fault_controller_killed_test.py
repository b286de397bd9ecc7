#!/usr/bin/env python3
"""Fault injection: SIGKILL the whole-body controller (/wbc) while the executor runs an arm action.
Asserts that the action fails within 1 s of wall time with "controller lost" in its log, that
automatic execution stops, that nothing hangs (the sim clock keeps running), and that a restarted
controller is used again: after a reset of the failure the behavior completes, the robot standing."""
import signal
import subprocess
import sys
import time
import unittest

import rospy
import rostest
from behavior_msgs.msg import TreeSnapshot
from behavior_run_watch import BehaviorRunWatch
from fault_test_support import LeafLogs, cli, kill_node, leaf_status, wait

class ControllerKilled(unittest.TestCase):
    def test_actions_fail_fast_and_a_restarted_controller_is_used_again(self):
        leaves = LeafLogs()
        watch = BehaviorRunWatch()
        ready = leaf_status("Arm ready")["id"]
        wait(lambda: leaves.has(ready, TreeSnapshot.STATUS_EXECUTING), 60.0, "'Arm ready' to execute")
        time.sleep(0.5)  # mid-motion
        killed_at = time.monotonic()
        kill_node("/wbc")
        wait(lambda: leaves.has(ready, TreeSnapshot.STATUS_FAILED), 5.0, "'Arm ready' to fail")
        detection = time.monotonic() - killed_at
        rospy.loginfo("fault_controller_killed: the action failed %.2f s after the kill", detection)
        self.assertLess(detection, 1.0)
        wait(lambda: any("controller lost" in text for text in leaves.logs.get(ready, [])), 2.0, "the reason")
        wait(lambda: leaves.automatic is False, 2.0, "automatic execution to stop")
        # Nothing hangs: the executor keeps publishing on a clock that still runs.
        stamp = leaves.stamp
        wait(lambda: leaves.stamp is not None and leaves.stamp > stamp + 0.5, 10.0, "the sim clock to advance")

        controller = subprocess.Popen(["rosrun", "humanoid_wbc", "wbc", "__name:=wbc"])
        try:
            wait(lambda: leaf_status("Arm home").get("canExecute"), 60.0, "the restarted controller to listen")
            cli("reset-failures")
            cli("next", "1")
            cli("auto", "on")
            wait(lambda: watch.finished and leaves.automatic is False, 60.0, "the rest of the behavior")
            for name in ("Arm ready", "Arm home", "Arm ready again"):
                self.assertFalse(leaf_status(name).get("hasFailed"), name)
            self.assertGreater(watch.min_pelvis, 0.6, "the robot fell")
        finally:
            controller.send_signal(signal.SIGINT)
            controller.wait(timeout=20)


if __name__ == "__main__":
    rospy.init_node("fault_controller_killed_test")
    rostest.rosrun("integration_tests", "fault_controller_killed", ControllerKilled, sys.argv)
