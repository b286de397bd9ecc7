#!/usr/bin/env python3
"""Unit test of behavior_core.leaf_timeline (no executor: snapshots and events built inline)."""
import json
import sys
import unittest

from behavior_core.leaf_timeline import LeafTimeline, phase_times
from behavior_msgs.msg import LeafEvent, NodeLogEntry, NodePayload, TreeSnapshot

EXECUTING, FAILED = TreeSnapshot.STATUS_EXECUTING, TreeSnapshot.STATUS_FAILED


def snapshot(nodes, next_node=0, payloads=()):
    """nodes: depth-first (id, child count, status bits); payloads: (id, name, type[, log entries])."""
    message = TreeSnapshot(root_id=nodes[0][0], next_node_id=next_node)
    message.ids = [n[0] for n in nodes]
    message.child_counts = [n[1] for n in nodes]
    message.status_bits = [n[2] for n in nodes]
    for payload in payloads:
        log = [NodeLogEntry(level=level, text=text) for level, text in (payload[3] if len(payload) > 3 else [])]
        message.full_payloads.append(NodePayload(id=payload[0], type=payload[2], log=log,
                                                 definition_json=json.dumps({"name": payload[1]})))
    return message


def event(kind, node_id=0, name="", reason=""):
    return LeafEvent(event=kind, node_id=node_id, name=name, type="Wait", reason=reason)


# Root 1 (a sequence) holds leaf 2, sequence 3 (leaves 4, 5) and leaf 6.
NAMES = [(1, "Root", "Sequence"), (2, "Look", "NeckAction"), (3, "Open door", "Sequence"),
         (4, "Turn lever", "ScrewPrimitiveAction"), (5, "Pull door open", "ScrewPrimitiveAction"), (6, "Done", "Checkpoint")]


def tree(bits=None, next_node=4, payloads=()):
    bits = bits or {}
    return snapshot([(1, 3, 0), (2, 0, bits.get(2, 0)), (3, 2, 0), (4, 0, bits.get(4, 0)), (5, 0, bits.get(5, 0)),
                     (6, 0, bits.get(6, 0))], next_node, payloads)


class LeafTimelineTest(unittest.TestCase):
    def test_events_make_runs_including_instant_leaves(self):
        timeline = LeafTimeline()
        timeline.on_snapshot(tree(payloads=NAMES), 0.0)
        self.assertEqual(timeline.top_level, [2, 3, 6])
        self.assertEqual(timeline.top_of[5], 3)
        shown = [timeline.on_event(event(LeafEvent.STARTED, 2, "Look"), 1.0),
                 timeline.on_event(event(LeafEvent.SUCCEEDED, 2, "Look"), 2.0),
                 timeline.on_event(event(LeafEvent.STARTED, 6, "Done"), 3.0),
                 timeline.on_event(event(LeafEvent.SUCCEEDED, 6, "Done"), 3.0),
                 timeline.on_event(event(LeafEvent.BEHAVIOR_COMPLETE), 3.0)]
        self.assertEqual([s[2] for s in shown], ["started", "succeeded", "started", "succeeded", "complete"])
        self.assertEqual(timeline.as_lists(), [["Look", "NeckAction", 1.0, 2.0, "succeeded"],
                                               ["Done", "Checkpoint", 3.0, 3.0, "succeeded"]])
        self.assertTrue(timeline.finished)
        self.assertEqual(timeline.finish_time, 3.0)
        self.assertIsNone(timeline.first_failed)

    def test_failure_keeps_the_leafs_reason_over_the_generic_one(self):
        timeline = LeafTimeline()
        timeline.on_snapshot(tree(payloads=NAMES), 0.0)
        timeline.on_event(event(LeafEvent.STARTED, 4, "Turn lever"), 1.0)
        timeline.on_snapshot(tree({4: FAILED}, payloads=[(4, "Turn lever", "ScrewPrimitiveAction",
                                                          [(NodeLogEntry.WARN, "lever frame stale"),
                                                           (NodeLogEntry.WARN, "failed")])]), 1.5)
        timeline.on_event(event(LeafEvent.FAILED, 4, "Turn lever"), 1.5)
        timeline.on_event(event(LeafEvent.HALTED, 4, "Turn lever"), 1.5)
        self.assertEqual(timeline.first_failed, (4, "Turn lever"))
        self.assertEqual(timeline.failure_reason(), "lever frame stale")
        self.assertEqual(timeline.halted, ("Turn lever", "lever frame stale"))
        self.assertEqual(timeline.runs[0].outcome, "failed")
        self.assertFalse(timeline.finished)

    def test_every_failure_is_kept_in_order_and_a_tolerated_one_does_not_halt(self):
        timeline = LeafTimeline()
        timeline.on_snapshot(tree(payloads=NAMES), 0.0)
        # A fallback's try failing: its catch runs, nothing halts.
        timeline.on_event(event(LeafEvent.STARTED, 2, "Look"), 1.0)
        timeline.on_event(event(LeafEvent.FAILED, 2, "Look"), 1.2)
        self.assertIsNone(timeline.halted)
        timeline.on_snapshot(tree({2: FAILED, 5: FAILED}), 2.0)  # a failure the events did not tell of
        self.assertEqual(list(timeline.failed.values()), ["Look", "Pull door open"])
        self.assertEqual(timeline.first_failed, (2, "Look"))
        self.assertEqual(timeline.first_start("Look"), 1.0)
        self.assertIsNone(timeline.first_start("Done"))

    def test_a_late_reader_takes_running_leaves_from_the_snapshot(self):
        timeline = LeafTimeline()  # connected after "Look" started: its STARTED event is lost
        seen = timeline.on_snapshot(tree({2: EXECUTING}, next_node=2, payloads=NAMES), 5.0)
        self.assertEqual(seen, [(5.0, "Look", "started", None)])
        timeline.on_event(event(LeafEvent.SUCCEEDED, 2, "Look"), 6.0)
        self.assertEqual(timeline.as_lists(), [["Look", "NeckAction", 5.0, 6.0, "succeeded"]])
        # A snapshot older than the event must not open the leaf again.
        timeline.on_snapshot(tree({2: EXECUTING}, next_node=2), 6.1)
        self.assertEqual(len(timeline.runs), 1)

    def test_a_run_seen_before_its_name_takes_the_name_when_it_comes(self):
        timeline = LeafTimeline()
        timeline.on_snapshot(tree({4: EXECUTING}), 1.0)  # no payloads yet
        self.assertEqual(timeline.runs[0].name, "#4")
        timeline.on_snapshot(tree({4: EXECUTING}, payloads=NAMES), 1.1)
        self.assertEqual(timeline.as_lists(), [["Turn lever", "ScrewPrimitiveAction", 1.0, None, "running"]])

    def test_without_events_the_samples_time_the_runs(self):
        timeline = LeafTimeline()
        timeline.on_snapshot(tree({4: EXECUTING}, payloads=NAMES), 1.0)
        timeline.on_snapshot(tree({5: EXECUTING}, next_node=5), 2.0)
        timeline.on_snapshot(tree(next_node=0), 3.0)
        self.assertEqual([r[0] for r in timeline.as_lists()], ["Turn lever", "Pull door open"])
        self.assertEqual(timeline.runs[1].end, 3.0)
        self.assertTrue(timeline.finished)
        self.assertEqual(timeline.finish_time, 3.0)
        timeline.on_snapshot(tree({4: EXECUTING}), 4.0)  # run again (a restarted executor)
        self.assertFalse(timeline.finished)

    def test_a_bad_definition_json_keeps_the_old_name(self):
        timeline = LeafTimeline()
        timeline.on_snapshot(tree(payloads=NAMES), 0.0)
        broken = tree()
        broken.full_payloads.append(NodePayload(id=2, type="NeckAction", definition_json="{not json"))
        timeline.on_snapshot(broken, 0.1)
        self.assertEqual(timeline.name(2), "Look")
        self.assertEqual(timeline.name(99), "#99")


class PhaseTimesTest(unittest.TestCase):
    RUNS = [["Look", "NeckAction", 1.0, 2.0, "succeeded"], ["Walk", "WalkAction", 2.0, 12.0, "succeeded"],
            ["Turn lever", "ScrewPrimitiveAction", 14.0, 16.0, "succeeded"],
            ["Pull door open", "ScrewPrimitiveAction", 16.0, 21.0, "succeeded"], ["Home", "ArmAction", 21.0, 23.0, "succeeded"]]
    DOOR = [{"phase": "approach", "from": ""}, {"phase": "unlatch", "from": "Turn lever"},
            {"phase": "open", "from": "Pull door open", "until": "Pull door open"}]

    def test_door_phases(self):
        self.assertEqual(phase_times(self.RUNS, self.DOOR), [("approach", 13.0), ("unlatch", 2.0), ("open", 5.0)])

    def test_a_list_names_each_door_kinds_leaf(self):
        push = [r[:] for r in self.RUNS]
        push[3][0] = "Push door wide"
        phases = [dict(p) for p in self.DOOR]
        phases[2] = {"phase": "open", "from": ["Pull door open", "Push door wide"],
                     "until": ["Pull door open", "Push door wide"]}
        self.assertEqual(phase_times(push, phases), [("approach", 13.0), ("unlatch", 2.0), ("open", 5.0)])
        self.assertEqual(phase_times(self.RUNS, phases), [("approach", 13.0), ("unlatch", 2.0), ("open", 5.0)])

    def test_an_origin_starts_the_first_phase(self):
        self.assertEqual(phase_times(self.RUNS, self.DOOR, origin=0.0)[0], ("approach", 14.0))

    def test_the_last_phase_ends_with_the_last_leaf_without_until(self):
        self.assertEqual(phase_times(self.RUNS, [{"phase": "all", "from": ""}]), [("all", 22.0)])

    def test_a_phase_whose_leaf_never_ran_has_no_time(self):
        phases = phase_times(self.RUNS[:2], self.DOOR)
        self.assertEqual([p for p, _ in phases], ["approach", "unlatch", "open"])
        self.assertEqual([s for _, s in phases], [None, None, None])
        self.assertEqual(phase_times([], self.DOOR), [("approach", None), ("unlatch", None), ("open", None)])


class LeafTimelineAndPhases(LeafTimelineTest, PhaseTimesTest):
    """Both suites in one result file (rostest reads one per test node)."""


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("behavior_core", "leaf_timeline", LeafTimelineAndPhases, sys.argv)
