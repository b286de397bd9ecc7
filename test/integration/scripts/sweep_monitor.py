#!/usr/bin/env python3
"""One run of door_sweep (test-only; it reads the simulator's ground truth, which behaviors never
do): watches the executor run its behavior on the simulator and the controller, optionally pushes
the pelvis while a named leaf executes, and writes the outcome as JSON to ~result_file, then exits
(the launch file marks it required, so the whole run ends with it).

Outcome: finished (the behavior ran to its end), max_open_deg (door), carried_m / held (carry),
fall (the controller's reason, or the ground-truth pelvis below MIN_PELVIS_HEIGHT), failed_leaf
and its reason (the leaf whose failure stopped the behavior, and its last warning or error log; a
fallback's try that fails is not one), sim_s, wall_s, push (what was applied),
timeline (every leaf run: name, type, start, end, outcome), started_s (~start_behavior: the sim time
automatic execution was turned on), start (the robot's first ground-truth
pose: x, y, yaw_deg) and start_distance_m (doors: from the doorway's middle),
door_contacts (doors: every body that touched the panel or lever, or a robot link that touched the
door's frame, from /sim/ground_truth/contacts: the largest force, the door angle and the leaf when
the contact first passed CONTACT_NEWTONS).

Parameters: ~task (door | carry), ~door, ~ball, ~hand, ~min_open_deg, ~min_distance, ~timeout
(s of wall time), ~settle (s of sim time watched after the behavior finished, for a late fall),
~push_newtons, ~push_duration, ~push_leaf, ~push_delay (s of sim time after the leaf starts),
~push_direction ([x, y, z] in the world), ~knock (m the ball is moved along the world's x on its
table, /sim/set_object_pose, as ~knock_leaf starts: a ball knocked away during the pick; 0: never),
~balance_log (CSV of /wbc/balance, empty: none),
~joint_log (CSV of the ~hand arm's joints from /joint_states at 50 Hz, empty: none),
~progress_file (one line per event, appended; empty: stdout), ~start_behavior (turn automatic
execution on with behavior_cli once this monitor hears the executor: the timeline starts at the
first leaf).
"""
import json
import math
import subprocess
import threading
import time
import xml.etree.ElementTree as ElementTree

import rospy
from behavior_core.leaf_timeline import LeafTimeline
from behavior_msgs.msg import CommandStatus, LeafEvent, SimContactArray, SimObjectStateArray, TreeSnapshot
from behavior_msgs.srv import SimApplyWrench, SimApplyWrenchRequest, SimSetObjectPose
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

MIN_PELVIS_HEIGHT = 0.6  # m above the floor, as the integration tests' watch
AT_LIMIT_RAD = math.radians(3.0)  # a joint this close to its URDF limit is reported at it
CONTACT_NEWTONS = 5.0  # a door contact counts from this force on (grazes and rests below it)


class SweepMonitor:
    def __init__(self):
        self.lock = threading.Lock()
        self.task = rospy.get_param("~task", "door")
        self.door = rospy.get_param("~door", "door")
        self.ball = rospy.get_param("~ball", "ball_1")
        self.hand = rospy.get_param("~hand", "right")
        self.min_open_deg = rospy.get_param("~min_open_deg", 30.0)
        self.min_distance = rospy.get_param("~min_distance", 2.0)
        self.timeout = rospy.get_param("~timeout", 240.0)
        self.settle = rospy.get_param("~settle", 3.0)
        self.push_newtons = rospy.get_param("~push_newtons", 0.0)
        self.push_duration = rospy.get_param("~push_duration", 0.2)
        self.push_leaf = rospy.get_param("~push_leaf", "Pull door open")
        self.push_delay = rospy.get_param("~push_delay", 1.0)
        self.push_direction = rospy.get_param("~push_direction", [-1.0, 0.0, 0.0])
        self.knock = rospy.get_param("~knock", 0.0)
        self.knock_leaf = rospy.get_param("~knock_leaf", "Right hand over ball")
        self.knocked = None  # what the knock did
        self.ball_pose = None  # the ball's latest ground-truth pose
        self.progress_file = rospy.get_param("~progress_file", "")
        self.result_file = rospy.get_param("~result_file")
        self.timeline = LeafTimeline()  # what the leaves did, and when (sim time)
        self.executing = set()  # names of the leaves executing now
        self.fall = self.fall_leaf = None
        self.failed_at = None  # wall time the failed leaf was seen
        self.last_failed_status = None
        self.max_open_deg = self.hinge_deg = 0.0
        self.min_pelvis = None
        self.start = None  # the robot's first ground-truth pose: [x, y, yaw_deg]
        self.started_s = None  # sim time automatic execution was turned on (~start_behavior)
        self.door_position = None  # the door's (its doorway middle on the floor): [x, y]
        self.ball_start, self.ball_now = None, None
        self.grasped = self.dropped = self.held = False
        self.push = None
        self.balance_log = None
        self.joint_limits = self.urdf_limits()
        self.joint_log, self.joint_log_next = None, 0.0
        path = rospy.get_param("~joint_log", "")
        if path:
            self.joint_log = open(path, "w")
        self.joints_at_failure = None  # joint -> "lower"/"upper" when the first leaf failed
        self.door_contacts = {}  # "a | b" -> {max_n, first_deg, first_leaf, first_s}
        path = rospy.get_param("~balance_log", "")
        if path:
            self.balance_log = open(path, "w")
            rospy.Subscriber("/wbc/balance", Float64MultiArray, self.on_balance, queue_size=50)
        rospy.Subscriber("/behavior_executor/tree_state", TreeSnapshot, self.on_tree, queue_size=5)
        self.event_subscriber = rospy.Subscriber("/behavior_executor/leaf_events", LeafEvent, self.on_event,
                                                 queue_size=200)
        rospy.Subscriber("/sim/ground_truth/objects", SimObjectStateArray, self.on_objects, queue_size=5)
        rospy.Subscriber("/wbc/command_status", CommandStatus, self.on_status, queue_size=100)
        if self.joint_log:  # 500 Hz into Python: only when asked for (failures read one message)
            rospy.Subscriber("/joint_states", JointState, self.on_joints, queue_size=5)
        if self.task == "door":
            rospy.Subscriber("/sim/ground_truth/contacts", SimContactArray, self.on_contacts, queue_size=5)

    def say(self, text):
        line = "[%7.2f s] %s" % (rospy.get_time(), text)
        if self.progress_file:
            with open(self.progress_file, "a") as f:
                f.write(line + "\n")
        else:
            print(line, flush=True)

    def on_balance(self, message):
        with self.lock:
            leaf = "|".join(sorted(self.executing))
            if self.balance_log.tell() == 0 and message.layout.dim:
                self.balance_log.write("time,leaf,hinge_deg," + message.layout.dim[0].label + "\n")
            self.balance_log.write("%.3f,%s,%.2f,%s\n" % (rospy.get_time(), leaf, self.hinge_deg,
                                                          ",".join("%.5f" % v for v in message.data)))

    def set_fall(self, reason):  # under the lock
        self.fall = reason
        self.fall_leaf = "|".join(sorted(self.executing)) or None  # what ran when it fell
        self.say("fall: %s (executing: %s)" % (reason, self.fall_leaf))

    def on_status(self, status):
        with self.lock:
            if status.status == CommandStatus.FAILED:
                self.last_failed_status = "%s: %s" % (status.command_id, status.reason)
                if "fell" in status.reason and self.fall is None:
                    self.set_fall(status.reason)

    def on_objects(self, message):
        with self.lock:
            for state in message.objects:
                if state.name == "robot":
                    z = state.pose.position.z
                    if self.start is None:
                        q = state.pose.orientation
                        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
                        self.start = [state.pose.position.x, state.pose.position.y, math.degrees(yaw)]
                    self.min_pelvis = z if self.min_pelvis is None else min(self.min_pelvis, z)
                    if z <= MIN_PELVIS_HEIGHT and self.fall is None:
                        self.set_fall("pelvis %.2f m above the floor (ground truth)" % z)
                elif state.name == self.door and self.task == "door":
                    if self.door_position is None:
                        self.door_position = [state.pose.position.x, state.pose.position.y]
                    hinge = dict(zip(state.joint_name, state.joint_position)).get("hinge", 0.0)
                    self.hinge_deg = math.degrees(hinge)
                    self.max_open_deg = max(self.max_open_deg, self.hinge_deg)
                elif state.name == self.ball and self.task == "carry" and not self.timeline.finished:
                    position = (state.pose.position.x, state.pose.position.y)
                    self.ball_pose = state.pose
                    if self.ball_start is None:
                        self.ball_start = position
                    self.ball_now = position
                    held = state.held_by == self.hand
                    self.dropped = self.dropped or (self.grasped and not held)
                    self.grasped = self.grasped or held
                    self.held = held

    @staticmethod
    def urdf_limits():
        try:
            root = ElementTree.fromstring(rospy.get_param("/robot_description", "<robot/>"))
        except ElementTree.ParseError:
            return {}
        limits = {}
        for joint in root.iter("joint"):
            limit = joint.find("limit")
            if joint.get("type") == "revolute" and limit is not None:
                limits[joint.get("name")] = (float(limit.get("lower", 0)), float(limit.get("upper", 0)))
        return limits

    def on_joints(self, message):
        with self.lock:
            now = rospy.get_time()
            if now >= self.joint_log_next:
                positions = dict(zip(message.name, message.position))
                self.joint_log_next = now + 0.02
                arm = [n for n in message.name if n.startswith(self.hand + "_") and
                       any(part in n for part in ("shoulder", "elbow", "wrist"))]
                if self.joint_log.tell() == 0:
                    self.joint_log.write("time,leaf,hinge_deg," + ",".join(arm) + "\n")
                self.joint_log.write("%.3f,%s,%.2f,%s\n" % (now, "|".join(sorted(self.executing)), self.hinge_deg,
                                                            ",".join("%.4f" % positions[n] for n in arm)))

    def joints_at_limits(self):
        try:
            joints = rospy.wait_for_message("/joint_states", JointState, 1.0)
        except rospy.ROSException:
            return None
        at = {}
        for name, q in zip(joints.name, joints.position):
            lower, upper = self.joint_limits.get(name, (-1e9, 1e9))
            if q <= lower + AT_LIMIT_RAD:
                at[name] = "lower"
            elif q >= upper - AT_LIMIT_RAD:
                at[name] = "upper"
        return at

    def on_contacts(self, message):
        door = self.door + "/"
        with self.lock:
            for c in message.contacts:
                names = (c.body_a, c.body_b)
                moving = [n for n in names if n in (door + "panel", door + "lever")]
                robot_on_frame = door + "frame" in names and any(n.startswith("robot/") for n in names)
                if not (moving or robot_on_frame) or all(n.startswith(door) for n in names) or \
                        c.normal_force < CONTACT_NEWTONS:
                    continue
                key = " | ".join(names)
                entry = self.door_contacts.get(key)
                if entry is None:
                    entry = self.door_contacts[key] = {
                        "max_n": 0.0, "first_deg": self.hinge_deg, "first_s": rospy.get_time(),
                        "first_leaf": "|".join(sorted(self.executing)) or None}
                    self.say("contact %s: %.0f N at door %.1f deg" % (key, c.normal_force, self.hinge_deg))
                if c.normal_force > entry["max_n"]:
                    entry.update(max_n=c.normal_force, max_deg=self.hinge_deg,
                                 max_at=[c.position.x, c.position.y, c.position.z])

    def on_tree(self, snapshot):
        with self.lock:
            for time_s, name, word, _ in self.timeline.on_snapshot(snapshot, rospy.get_time()):
                self.say("leaf '%s' executing" % name)
            self.executing = set(self.timeline.executing_names())

    def on_event(self, event):
        with self.lock:
            failed_before = self.timeline.first_failed
            _, name, word, _ = self.timeline.on_event(event, event.stamp.to_sec())
            self.executing = set(self.timeline.executing_names())
            if word == "started":
                self.say("leaf '%s' executing" % name)
            elif word == "failed" and failed_before is None:
                self.say("leaf '%s' failed" % name)
            elif word == "complete":
                self.say("behavior finished")

    def maybe_push(self):
        if self.push_newtons <= 0 or self.push is not None:
            return
        with self.lock:
            start = self.timeline.first_start(self.push_leaf)
            if start is None or rospy.get_time() < start + self.push_delay:
                return
        d = self.push_direction
        norm = math.sqrt(sum(v * v for v in d)) or 1.0
        request = SimApplyWrenchRequest(body="robot", at_center_of_mass=True, duration=self.push_duration)
        request.wrench.force.x, request.wrench.force.y, request.wrench.force.z = (
            self.push_newtons * v / norm for v in d)
        try:
            rospy.wait_for_service("/sim/apply_wrench", 5.0)
            reply = rospy.ServiceProxy("/sim/apply_wrench", SimApplyWrench)(request)
            self.push = {"newtons": self.push_newtons, "duration": self.push_duration, "leaf": self.push_leaf,
                         "at": rospy.get_time(), "ok": reply.success, "message": reply.message}
        except (rospy.ROSException, rospy.ServiceException) as e:
            self.push = {"ok": False, "message": str(e)}
        self.say("push %.0f N for %.2f s: %s" % (self.push_newtons, self.push_duration,
                                                  "applied" if self.push.get("ok") else self.push["message"]))

    def maybe_knock(self):
        if self.knock == 0.0 or self.knocked is not None:
            return
        with self.lock:
            if self.timeline.first_start(self.knock_leaf) is None or self.ball_pose is None:
                return
            pose = self.ball_pose
        pose.position.x += self.knock
        try:
            rospy.wait_for_service("/sim/set_object_pose", 5.0)
            reply = rospy.ServiceProxy("/sim/set_object_pose", SimSetObjectPose)(name=self.ball, pose=pose)
            self.knocked = {"meters": self.knock, "leaf": self.knock_leaf, "at": rospy.get_time(),
                            "ok": reply.success, "message": reply.message}
        except (rospy.ROSException, rospy.ServiceException) as e:
            self.knocked = {"ok": False, "message": str(e)}
        self.say("ball moved %.2f m along x: %s" % (self.knock, "done" if self.knocked["ok"] else self.knocked["message"]))

    def carried(self):
        if self.ball_start is None or self.ball_now is None:
            return 0.0
        return math.hypot(self.ball_now[0] - self.ball_start[0], self.ball_now[1] - self.ball_start[1])

    def start_behavior(self, timeout=60.0):
        """Turns automatic execution on once this monitor hears the executor's leaf events, so the
        timeline holds every leaf from the first (the launch starts the executor with auto off).
        Returns why it could not, or None."""
        deadline = time.monotonic() + timeout
        while self.event_subscriber.get_num_connections() == 0:
            if time.monotonic() > deadline or rospy.is_shutdown():
                return "no connection to /behavior_executor/leaf_events within %.0f s" % timeout
            time.sleep(0.1)
        reply = ""
        while time.monotonic() < deadline and not rospy.is_shutdown():
            asked = rospy.get_time()  # the behavior cannot start before it is asked to
            result = subprocess.run(["rosrun", "behavior_core", "behavior_cli", "auto", "on"], stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, universal_newlines=True, timeout=30)
            if result.returncode == 0:
                with self.lock:
                    self.started_s = asked
                self.say("automatic execution on")
                return None
            reply = result.stdout.strip()
            time.sleep(0.5)
        return "behavior_cli auto on failed: " + reply

    def run(self):
        begin = time.monotonic()
        outcome = "timeout"
        if rospy.get_param("~start_behavior", False):
            trouble = self.start_behavior()
            if trouble:
                self.say(trouble)
                self.write("not started: " + trouble, time.monotonic() - begin)
                return
        while not rospy.is_shutdown():
            self.maybe_push()
            self.maybe_knock()
            with self.lock:
                read_joints = self.timeline.first_failed is not None and self.joints_at_failure is None
            if read_joints:  # outside the lock: the callbacks go on meanwhile
                self.joints_at_failure = self.joints_at_limits() or {}
            with self.lock:
                if self.fall is not None:
                    outcome = "fell"
                    break
                if self.timeline.halted is not None:
                    # A failure that stopped the behavior (a fallback's try may fail: its catch runs).
                    # A fall fails the leaves too; its report may come a moment later.
                    self.failed_at = self.failed_at or time.monotonic()
                    if time.monotonic() > self.failed_at + 1.0:
                        outcome = "leaf failed"
                        break
                if self.timeline.finished and rospy.get_time() >= self.timeline.finish_time + self.settle:
                    outcome = "finished"
                    break
            if time.monotonic() - begin > self.timeout:
                break
            time.sleep(0.1)
        self.write(outcome, time.monotonic() - begin)

    def write(self, outcome, wall_s):
        with self.lock:
            result = {"outcome": outcome, "finished": outcome == "finished", "fall": self.fall,
                      "sim_s": rospy.get_time(), "wall_s": wall_s, "push": self.push, "knock": self.knocked,
                      "min_pelvis_z": self.min_pelvis, "executing": sorted(self.executing),
                      "timeline": self.timeline.as_lists(), "start": self.start}
            if self.started_s is not None:
                result["started_s"] = self.started_s
            if self.start and self.door_position:
                result["start_distance_m"] = math.hypot(self.start[0] - self.door_position[0],
                                                        self.start[1] - self.door_position[1])
            if self.fall is not None:
                result["failed_leaf"] = self.fall_leaf
                result["failed_reason"] = self.fall
            elif self.timeline.halted is not None:
                result["failed_leaf"], reason = self.timeline.halted
                result["failed_reason"] = reason or self.last_failed_status
                result["joints_at_limits"] = self.joints_at_failure
            if self.task == "door":
                result["max_open_deg"] = self.max_open_deg
                result["door_contacts"] = self.door_contacts
                result["success"] = result["finished"] and not self.fall and self.max_open_deg >= self.min_open_deg
            else:
                held = self.held
                result.update(carried_m=self.carried(), grasped=self.grasped, dropped=self.dropped, held=held)
                result["success"] = (result["finished"] and not self.fall and self.grasped and not self.dropped and
                                     held and self.carried() >= self.min_distance)
        for log in (self.balance_log, self.joint_log):
            if log:
                log.close()
        with open(self.result_file, "w") as f:
            json.dump(result, f)
        self.say("done: %s" % outcome)


if __name__ == "__main__":
    rospy.init_node("sweep_monitor")
    SweepMonitor().run()
