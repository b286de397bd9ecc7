#!/usr/bin/env python3
"""Unit test of the trials' scoring and report (scripts/trials_report.py) on results built inline:
phase times from the leaf timeline, success rates, medians and worsts of the successful episodes
only, the failed episodes' leaf and reason, the CSV, the Markdown, the plots and the BENCH lines."""
import csv
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "scripts"))
from trials_report import write_report  # noqa: E402

PHASES = {"door": [{"phase": "approach", "from": ""}, {"phase": "unlatch", "from": "Turn lever"},
                   {"phase": "open", "from": "Pull door open", "until": "Pull door open"}]}


def door_run(seed, walk_s, success=True):
    timeline = [["Look at the door", "NeckAction", 0.2, 1.2, "succeeded"],
                ["Walk to the lever", "WalkAction", 1.2, 1.2 + walk_s, "succeeded"],
                ["Turn lever", "ScrewPrimitiveAction", 2.0 + walk_s, 4.0 + walk_s, "succeeded"],
                ["Pull door open", "ScrewPrimitiveAction", 4.0 + walk_s, 9.0 + walk_s, "succeeded" if success else "failed"]]
    if success:
        timeline.append(["Right arm home", "ArmAction", 9.0 + walk_s, 10.5 + walk_s, "succeeded"])
    result = {"seed": seed, "success": success, "start_distance_m": 1.5 + walk_s / 20.0, "outcome": "finished" if success else "leaf failed",
              "fall": None, "max_open_deg": 40.0 if success else 3.0, "timeline": timeline, "started_s": 0.2}
    if not success:
        result.update(failed_leaf="Pull door open", failed_reason="the grasp slipped | twice")
    return result


class TrialsReport(unittest.TestCase):
    def test_report_of_two_tasks(self):
        results = {"door_right_pull": [door_run(1, 10.0), door_run(2, 14.0), door_run(3, 12.0, success=False)],
                   "door_left_pull": [door_run(1, 11.0)]}
        with tempfile.TemporaryDirectory() as out:
            summary, bench = write_report(results, PHASES, out, "trials --test")
            right = summary["door_right_pull"]
            self.assertEqual((right["episodes"], right["successes"]), (3, 2))
            self.assertAlmostEqual(right["rate"], 2 / 3)
            # Successful episodes only: approach 11.8 and 15.8 s, the failed one's 13.8 s left out.
            self.assertAlmostEqual(right["times"]["phase_approach"][0], 13.8)
            self.assertAlmostEqual(right["times"]["phase_approach"][1], 15.8)
            self.assertAlmostEqual(right["times"]["phase_unlatch"][0], 2.0)
            self.assertAlmostEqual(right["times"]["phase_open"][1], 5.0)
            self.assertAlmostEqual(right["times"]["total_s"][0], 22.3)
            self.assertEqual(right["failures"], [(3, "Pull door open", "the grasp slipped | twice")])
            self.assertIn("BENCH trial_success_rate task=door_right_pull episodes=3 value=0.67", bench)
            self.assertIn("BENCH trial_success_rate task=door_left_pull episodes=1 value=1.00", bench)
            self.assertIn("BENCH trial_phase_s task=door_right_pull phase=approach stat=worst value=15.8", bench)
            self.assertIn("BENCH trial_time_s task=door_left_pull stat=median value=21.3", bench)
            with open(os.path.join(out, "trials.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertEqual(len(rows), 4)
            self.assertEqual(rows[2]["success"], "False")
            self.assertEqual(rows[2]["failed_leaf"], "Pull door open")
            self.assertEqual(rows[0]["phase_approach"], "11.80")
            with open(os.path.join(out, "trials.md")) as f:
                report = f.read()
            self.assertIn("| door_right_pull | 3 | 2 | 0.67 | 0 | 22.3 / 24.3 |", report)
            self.assertIn("| 2.00 - 2.20 |\n", report)  # the start distances' range, failed episodes too
            self.assertIn("| door_right_pull | 3 | Pull door open | the grasp slipped / twice |", report)
            self.assertIn("![Phase times beside the paper's](trials_phases.png)", report)
            for picture in ("trials_phases.png", "trials_gantt.png"):
                path = os.path.join(out, picture)
                self.assertGreater(os.path.getsize(path), 5000, picture)
                with open(path, "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", picture)

    def test_no_successful_episode_has_no_times_and_no_gantt(self):
        with tempfile.TemporaryDirectory() as out:
            summary, bench = write_report({"door_right_push": [door_run(1, 9.0, success=False)]}, PHASES, out, "t")
            self.assertEqual(summary["door_right_push"]["times"], {})
            self.assertEqual(bench, ["BENCH trial_success_rate task=door_right_push episodes=1 value=0.00"])
            self.assertFalse(os.path.exists(os.path.join(out, "trials_gantt.png")))


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("integration_tests", "trials_report", TrialsReport, sys.argv)
