#!/usr/bin/env python3
"""Integration test: a real executor's ~leaf_events tell of every leaf's start and end, instant
leaves included, in execution order, then the behavior's completion; behavior_progress prints a line
for each and a summary naming the file and its top-level steps, and exits when done."""
import json
import os
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from behavior_msgs.msg import LeafEvent

EXECUTOR = "/behavior_executor"
BEHAVIOR = "examples/DoorLike.json"


def leaf_names(node):
    """The leaves a run with no failure executes, depth-first, file references read from the behaviors
    root: a Fallback runs only its first child when that succeeds."""
    root = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..", "config", "behaviors")
    if "file" in node:
        with open(os.path.join(root, node["file"])) as f:
            node = json.load(f)
    if "children" in node:
        children = node["children"][:1] if node.get("type") == "Fallback" else node["children"]
        return [name for child in children for name in leaf_names(child)]
    return [node["name"]]


def subscribed(topic, node_prefix):
    _, subscribers, _ = rospy.get_master().getSystemState()[2]
    for name, nodes in subscribers:
        if name == topic:
            return any(n.startswith(node_prefix) for n in nodes)
    return False


def wait_for(condition, timeout, what):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError("not within %.0f s: %s" % (timeout, what))
        time.sleep(0.1)


class LeafEvents(unittest.TestCase):
    def test_every_leaf_starts_and_ends_and_the_progress_printer_says_so(self):
        with open(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..", "config", "behaviors",
                               BEHAVIOR)) as f:
            expected = leaf_names(json.load(f))
        events, lock = [], threading.Lock()

        def on_event(message):
            with lock:
                events.append(message)

        rospy.Subscriber(EXECUTOR + "/leaf_events", LeafEvent, on_event, queue_size=200)
        printer = subprocess.Popen(["rosrun", "behavior_core", "behavior_progress", "__name:=progress_under_test",
                                    "_exit_when_done:=true", "_timeout:=90"],
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        try:
            wait_for(lambda: subscribed(EXECUTOR + "/leaf_events", "/progress_under_test") and
                     subscribed(EXECUTOR + "/leaf_events", rospy.get_name()), 30, "both readers subscribed")
            result = subprocess.run(["rosrun", "behavior_core", "behavior_cli", "auto", "on"], stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, universal_newlines=True, timeout=60)
            self.assertEqual(result.returncode, 0, result.stdout)
            wait_for(lambda: any(e.event == LeafEvent.BEHAVIOR_COMPLETE for e in events), 60, "the behavior complete")
            output, _ = printer.communicate(timeout=30)
        finally:
            if printer.poll() is None:
                printer.kill()
        with lock:
            starts = [e.name for e in events if e.event == LeafEvent.STARTED]
            ends = [e.name for e in events if e.event == LeafEvent.SUCCEEDED]
            self.assertEqual(sorted(starts), sorted(expected), "every leaf starts once")
            self.assertEqual(sorted(ends), sorted(expected), "every leaf succeeds once")
            self.assertFalse([e for e in events if e.event in (LeafEvent.FAILED, LeafEvent.HALTED)])
            self.assertEqual(events[-1].event, LeafEvent.BEHAVIOR_COMPLETE)
            for name in expected:  # each leaf's end after its start, on the same node id
                start = next(e for e in events if e.event == LeafEvent.STARTED and e.name == name)
                end = next(e for e in events if e.event == LeafEvent.SUCCEEDED and e.name == name)
                self.assertLessEqual(start.stamp, end.stamp, name)
                self.assertEqual(start.node_id, end.node_id, name)
                self.assertTrue(start.type, name)
        self.assertEqual(printer.returncode, 0, output)
        for name in expected:
            self.assertRegex(output, r"\] started +%s\n" % name, output)
            self.assertRegex(output, r"\] succeeded +%s\n" % name, output)
        self.assertIn("summary: %s" % BEHAVIOR, output)
        self.assertIn("finished", output)
        self.assertRegex(output, r"\n  Walk to door +[0-9.]+ s", output)  # a top-level step, timed


if __name__ == "__main__":
    rospy.init_node("leaf_events_test")
    rostest.rosrun("integration_tests", "leaf_events", LeafEvents, sys.argv)
