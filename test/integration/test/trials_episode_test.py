#!/usr/bin/env python3
"""Integration test of the trials tool: one episode of ~task with ~seed through door_sweep and
sweep_monitor on the simulator; the episode succeeds, and the report has its row with the phase
times, the CSV its leaf-timed phases, the plots exist, and the BENCH lines are printed."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest


class TrialsEpisode(unittest.TestCase):
    def test_one_episode_is_run_scored_and_reported(self):
        task, seed = rospy.get_param("~task", "door_right_pull"), rospy.get_param("~seed", 1)
        with tempfile.TemporaryDirectory() as out:
            result = subprocess.run(["rosrun", "integration_tests", "trials", "--tasks", task, "--episodes", "1",
                                     "--first-seed", str(seed), "--out", out, "-q"],
                                    stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                                    timeout=400)
            self.assertEqual(result.returncode, 0, result.stdout)
            self.assertIn("BENCH trial_success_rate task=%s episodes=1 value=1.00" % task, result.stdout)
            with open(os.path.join(out, "trials.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertEqual(len(rows), 1)
            row = rows[0]
            self.assertEqual((row["task"], row["seed"], row["success"], row["fall"]), (task, str(seed), "True", "no"))
            distance = float(row["start_distance_m"])
            self.assertTrue(1.4 <= distance <= 2.6, "start %.2f m from the doorway" % distance)
            approach, unlatch, opening = (float(row["phase_" + p]) for p in ("approach", "unlatch", "open"))
            self.assertGreater(approach, 5.0)  # a walk of at least a metre and the reach
            self.assertTrue(0.5 < unlatch < 10.0 and 1.0 < opening < 20.0, row)
            self.assertGreaterEqual(float(row["total_s"]), approach + unlatch + opening)
            with open(os.path.join(out, "trials.md")) as f:
                report = f.read()
            self.assertIn("| %s | 1 | 1 | 1.00 | 0 |" % task, report)
            for picture in ("trials_phases.png", "trials_gantt.png"):
                self.assertGreater(os.path.getsize(os.path.join(out, picture)), 5000, picture)


if __name__ == "__main__":
    rospy.init_node("trials_episode_test")
    rostest.rosrun("integration_tests", "trials_episode", TrialsEpisode, sys.argv)
