#!/usr/bin/env python3
"""Fault injection: SIGKILL the behavior executor while an arm action runs. Asserts that the
controller completes the motion it was given and holds the robot standing while no executor runs,
that the restarted executor reloads its behavior file (automatic execution off: a restart never
moves the robot by itself), and that an operator's `behavior_cli watch`, started before the kill,
follows the new executor without being restarted; the operator then finishes the behavior."""
import signal
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from behavior_msgs.msg import CommandStatus, TreeSnapshot
from behavior_run_watch import BehaviorRunWatch
from fault_test_support import LeafLogs, cli, kill_node, leaf_status, wait


class WatchingOperator:
    """`behavior_cli watch` in the background; its output lines, as they come."""

    def __init__(self):
        self.lines = []
        self.process = subprocess.Popen(["rosrun", "behavior_core", "behavior_cli", "--operator", "watcher", "watch"],
                                        stdout=subprocess.PIPE, universal_newlines=True)
        threading.Thread(target=self.read, daemon=True).start()

    def read(self):
        for line in self.process.stdout:
            self.lines.append(line)


class ExecutorKilled(unittest.TestCase):
    def test_the_robot_is_held_and_the_restarted_executor_is_followed(self):
        statuses = {}
        rospy.Subscriber("/wbc/command_status", CommandStatus,
                         lambda status: statuses.__setitem__(status.command_id, status.status), queue_size=100)
        leaves = LeafLogs()
        watch = BehaviorRunWatch()
        operator = WatchingOperator()
        ready = leaf_status("Arm ready")["id"]
        wait(lambda: leaves.has(ready, TreeSnapshot.STATUS_EXECUTING), 60.0, "'Arm ready' to execute")
        wait(lambda: any(line for line in operator.lines), 20.0, "the watching operator's first line")
        time.sleep(0.5)  # mid-motion
        kill_node("/behavior_executor")
        killed_at = rospy.get_time()
        # The controller finishes the arm motion it was given, and the robot stands.
        wait(lambda: any(command.startswith("Arm ready#") and status == CommandStatus.COMPLETED
                         for command, status in statuses.items()), 20.0, "the controller to complete 'Arm ready'")
        wait(lambda: rospy.get_time() > killed_at + 5.0, 60.0, "5 s of sim time without an executor")
        self.assertGreater(watch.min_pelvis, 0.6, "the robot fell while no executor ran")
        self.assertIsNone(operator.process.poll(), "the watching CLI exited when the executor died")
        lines_before = len(operator.lines)

        executor = subprocess.Popen(["rosrun", "behavior_core", "behavior_executor", "__name:=behavior_executor",
                                     "_auto:=false"])
        try:
            status = leaf_status("Arm ready")  # a fresh CLI syncs with the new executor
            self.assertFalse(status["isExecuting"])
            wait(lambda: len(operator.lines) > lines_before, 20.0, "the watching operator to follow the new executor")
            self.assertIsNone(operator.process.poll())
            cli("next", "1")
            cli("auto", "on")
            wait(lambda: watch.finished and leaves.automatic is False, 60.0, "the rest of the behavior")
            self.assertFalse(leaf_status("Arm ready again")["hasFailed"])
            self.assertGreater(watch.min_pelvis, 0.6, "the robot fell")
        finally:
            operator.process.send_signal(signal.SIGINT)
            executor.send_signal(signal.SIGINT)
            executor.wait(timeout=20)


if __name__ == "__main__":
    rospy.init_node("fault_executor_killed_test")
    rostest.rosrun("integration_tests", "fault_executor_killed", ExecutorKilled, sys.argv)
