#!/usr/bin/env python3
"""Rostest: two scene panels ("Scene A", "Scene B") in one real rviz under Xvfb, on the executor's
behavior scene. Panel A's own editors and buttons (through its test hook) set up a CompositeFrame
between two static frames, freeze it and delete it; after each step the robot's scene/state holds
it and panel B's table shows it; a setup of an unknown type is refused in A's status line and
changes neither the robot's scene nor B. A screenshot of rviz is saved to ~artifacts. Waits on
conditions with a wall-clock ~timeout, never sleeps."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from behavior_msgs.msg import SceneState
from std_msgs.msg import String

RVIZ_CONFIG = """Panels:
  - Class: rviz_behavior_panel/Scene
    Name: Scene A
    Executor: {executor}
  - Class: rviz_behavior_panel/Scene
    Name: Scene B
    Executor: {executor}
Visualization Manager:
  Class: ""
  Displays:
    - Class: rviz/Grid
      Name: Grid
      Enabled: true
  Global Options:
    Fixed Frame: world
Window Geometry:
  Height: 900
  Width: 1400
"""
SETUP_FIELDS = json.dumps({"mode": "approach", "frameA": "scene_panel_test/robot", "frameB": "scene_panel_test/table",
                           "distance": 0.5})


class Hook:
    """One panel's test hook: a command out, the reply with its sequence number back."""

    def __init__(self, name, cond):
        self.cond, self.replies, self.seq = cond, {}, 0
        self.publisher = rospy.Publisher("/behavior_panel_test/%s/command" % name, String, queue_size=10)
        rospy.Subscriber("/behavior_panel_test/%s/state" % name, String, self.on_state, queue_size=20)

    def on_state(self, message):
        reply = json.loads(message.data)
        with self.cond:
            self.replies[reply.get("seq", 0)] = reply
            self.cond.notify_all()

    def connected(self):
        return self.publisher.get_num_connections() > 0


class ScenePanelInRviz(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.executor = rospy.get_param("~executor", "/behavior_executor")
        cls.timeout = rospy.get_param("~timeout", 60.0)
        cls.artifacts = rospy.get_param("~artifacts", "/tmp/rviz_behavior_panel_screenshots")
        os.makedirs(cls.artifacts, exist_ok=True)
        cls.cond = threading.Condition()
        cls.state = None
        rospy.Subscriber(cls.executor + "/scene/state", SceneState, cls.on_scene_state, queue_size=2)
        cls.dir = tempfile.mkdtemp(prefix="scene_panel_test_")
        config = os.path.join(cls.dir, "scene_panels.rviz")
        with open(config, "w") as f:
            f.write(RVIZ_CONFIG.format(executor=cls.executor))
        cls.display, cls.xvfb = None, None
        for number in range(120, 200):  # a display nobody else holds
            if os.path.exists("/tmp/.X%d-lock" % number):
                continue
            xvfb = subprocess.Popen(["Xvfb", ":%d" % number, "-screen", "0", "1400x900x24", "-nolisten", "tcp"],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            deadline = time.monotonic() + 10.0
            while time.monotonic() < deadline and xvfb.poll() is None and \
                    not os.path.exists("/tmp/.X11-unix/X%d" % number):
                time.sleep(0.1)
            if xvfb.poll() is None and os.path.exists("/tmp/.X11-unix/X%d" % number):
                cls.display, cls.xvfb = ":%d" % number, xvfb
                break
            xvfb.kill()
        env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", BEHAVIOR_PANEL_TEST_HOOKS="1")
        if cls.display:
            env["DISPLAY"] = cls.display
        cls.rviz = subprocess.Popen(["rviz", "-d", config, "__name:=scene_panel_test_rviz"], env=env,
                                    stdout=open(os.path.join(cls.dir, "rviz.log"), "w"), stderr=subprocess.STDOUT)
        cls.a, cls.b = Hook("scene_a", cls.cond), Hook("scene_b", cls.cond)

    @classmethod
    def tearDownClass(cls):
        for process in (cls.rviz, cls.xvfb):
            if process and process.poll() is None:
                process.terminate()
                try:
                    process.wait(10.0)
                except subprocess.TimeoutExpired:
                    process.kill()
        shutil.rmtree(cls.dir, ignore_errors=True)

    @classmethod
    def on_scene_state(cls, message):
        with cls.cond:
            cls.state = message
            cls.cond.notify_all()

    def wait_for(self, what, condition, timeout=None):
        deadline = time.monotonic() + (timeout or self.timeout)
        with self.cond:
            while True:
                value = condition()
                if value:
                    return value
                left = deadline - time.monotonic()
                if left <= 0 or rospy.is_shutdown():
                    self.fail("timed out waiting for %s" % what)
                self.cond.wait(min(left, 0.2))

    def command(self, hook, **fields):
        """Sends a command and returns the panel's state right after it ran."""
        with self.cond:
            hook.seq += 1
            seq = hook.seq
        hook.publisher.publish(String(json.dumps(dict(fields, seq=seq))))
        reply = self.wait_for("panel reply %d to %s" % (seq, fields), lambda: hook.replies.get(seq))
        self.assertEqual(reply["error"], "", reply)
        return reply

    def poll(self, hook, what, condition):
        """Asks the panel for its state until condition(state) holds."""
        deadline = time.monotonic() + self.timeout
        while True:
            state = self.command(hook, op="state")
            if condition(state):
                return state
            if time.monotonic() > deadline:
                self.fail("timed out waiting for %s; last state %s" % (what, state))
            with self.cond:
                self.cond.wait(0.2)  # the next scene state, or a little time

    @staticmethod
    def row(state, name):
        return next((r for r in state["objects"] if r[0] == name), None)

    def robot_object(self, name):  # under the lock
        return next((o for o in self.state.objects if o.name == name), None) if self.state else None

    def screenshot(self, name):
        if not self.display:
            return
        path = os.path.join(self.artifacts, name)
        subprocess.run(["import", "-display", self.display, "-window", "root", path], timeout=30, check=False)
        rospy.loginfo("scene_panel_in_rviz_test: screenshot %s", path)

    def test_panel_a_edits_the_scene_and_panel_b_sees_each_step(self):
        self.assertIsNotNone(self.display, "no Xvfb display could be started")
        self.wait_for("both panels' test hooks (rviz up)", lambda: self.a.connected() and self.b.connected(), 90.0)
        self.wait_for("the robot's scene state", lambda: self.state is not None)

        reply = self.command(self.a, op="setup", name="approach", type="CompositeFrame", fields=SETUP_FIELDS)
        state = self.poll(self.a, "A's setup answered", lambda s: s["status"] not in ("", "setup..."))
        self.assertNotIn("refused", state["status"], state)
        self.wait_for("the robot's scene to hold 'approach'", lambda: self.robot_object("approach"))
        with self.cond:
            self.assertEqual(self.robot_object("approach").type, "CompositeFrame")
        b = self.poll(self.b, "'approach' in B's table", lambda s: self.row(s, "approach"))
        self.assertEqual(self.row(b, "approach")[1], "CompositeFrame")

        self.command(self.a, op="select", object="approach")
        self.command(self.a, op="click", button="freeze")
        self.wait_for("'approach' frozen on the robot", lambda: self.robot_object("approach").frozen)
        self.poll(self.b, "'approach' frozen in B's table",
                  lambda s: self.row(s, "approach") and self.row(s, "approach")[2].startswith("frozen"))
        self.screenshot("scene_panels_frozen.png")

        with self.cond:
            before = sorted(o.name for o in self.state.objects)
        self.command(self.a, op="setup", name="bogus", type="NoSuchType", fields="{}")
        state = self.poll(self.a, "A's refusal", lambda s: s["status"].startswith("refused"))
        self.assertIn("unknown scene object type 'NoSuchType'", state["status"])
        with self.cond:
            self.assertEqual(sorted(o.name for o in self.state.objects), before)
        self.assertIsNone(self.row(self.command(self.b, op="state"), "bogus"))

        self.command(self.a, op="select", object="approach")
        self.command(self.a, op="click", button="delete")
        self.wait_for("'approach' gone from the robot", lambda: self.robot_object("approach") is None)
        self.poll(self.b, "'approach' gone from B's table", lambda s: self.row(s, "approach") is None)


if __name__ == "__main__":
    rospy.init_node("scene_panel_in_rviz_test")
    rostest.rosrun("rviz_behavior_panel", "scene_panel_in_rviz", ScenePanelInRviz, sys.argv)
