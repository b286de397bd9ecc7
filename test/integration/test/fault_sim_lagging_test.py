#!/usr/bin/env python3
"""Fault injection: the simulator at a tenth of real time. Asserts that the clock really runs
about 10x slow, that an operator's edit is applied and acknowledged (wall-time timeouts), and that
the behavior then runs to its end with no leaf failed or timed out, the robot standing."""
import sys
import time
import unittest

import rospy
import rostest
from behavior_run_watch import BehaviorRunWatch
from fault_test_support import cli, leaf_status, wait


class SimLagging(unittest.TestCase):
    def test_a_slow_simulator_slows_the_behavior_and_breaks_nothing(self):
        watch = BehaviorRunWatch()
        wait(lambda: rospy.get_time() > 0.5, 60.0, "the sim clock to start")
        wall, sim = time.monotonic(), rospy.get_time()
        time.sleep(3.0)
        factor = (rospy.get_time() - sim) / (time.monotonic() - wall)
        rospy.loginfo("fault_sim_lagging: real-time factor %.3f", factor)
        self.assertLess(factor, 0.15)
        cli("set", "Pause", "duration", "0.4")  # exits non-zero unless applied and acknowledged
        self.assertEqual(leaf_status("Pause")["canExecute"], True)
        cli("auto", "on")
        wait(lambda: watch.finished, 150.0, "the behavior to finish at a tenth of real time")
        for name in ("Arm ready", "Pause", "Arm home"):
            self.assertFalse(leaf_status(name)["hasFailed"], name)
        self.assertGreater(watch.min_pelvis, 0.6, "the robot fell")


if __name__ == "__main__":
    rospy.init_node("fault_sim_lagging_test")
    rostest.rosrun("integration_tests", "fault_sim_lagging", SimLagging, sys.argv)
