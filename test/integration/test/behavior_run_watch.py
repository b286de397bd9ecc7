"""What the integration tests watch while the executor runs a behavior on the simulator: the
behavior tree's state (finished, or which leaf failed) and, from the simulator's ground truth
(which only tests read), the robot's lowest pelvis height and the objects' states."""
import threading
import time

import rospy
from behavior_core.leaf_timeline import LeafTimeline
from behavior_msgs.msg import LeafEvent, SimObjectStateArray, TreeSnapshot

MIN_PELVIS_HEIGHT = 0.6  # m; below it the robot has fallen
REASON_WAIT = 1.0  # s of wall time a failure waits for its reason


class BehaviorRunWatch:
    def __init__(self, executor="/behavior_executor", tolerated=()):
        """tolerated: names of leaves whose failure does not fail the run (a fallback's try that
        the test expects to fail)."""
        self.lock = threading.Lock()
        self.tolerated = set(tolerated)
        self.timeline = LeafTimeline()  # from the tree state's samples: finished, the first failed leaf
        self.finished = False
        self.failed_leaf = None  # (node id, name) of the first failed leaf not tolerated
        self.failed_at = None
        self.min_pelvis = None
        self.objects = {}  # name -> latest SimObjectState
        self.object_callbacks = []
        rospy.Subscriber(executor + "/tree_state", TreeSnapshot, self.on_tree, queue_size=5)
        # The timeline's events: also why a leaf failed, for the failure message (a CI log keeps
        # nothing else of the executor's).
        rospy.Subscriber(executor + "/leaf_events", LeafEvent, self.on_leaf_event, queue_size=50)
        rospy.Subscriber("/sim/ground_truth/objects", SimObjectStateArray, self.on_objects, queue_size=5)

    def on_objects(self, message):
        with self.lock:
            for state in message.objects:
                self.objects[state.name] = state
                if state.name == "robot":
                    z = state.pose.position.z
                    self.min_pelvis = z if self.min_pelvis is None else min(self.min_pelvis, z)
            for callback in self.object_callbacks:
                callback(self.objects)

    def on_leaf_event(self, event):
        with self.lock:
            self.timeline.on_event(event, time.monotonic())
            self.update_failure()

    def on_tree(self, snapshot):
        with self.lock:
            self.timeline.on_snapshot(snapshot, time.monotonic())
            self.update_failure()

    def update_failure(self):  # under the lock
        self.finished = self.timeline.finished
        if self.failed_leaf is None:
            self.failed_leaf = next(
                ((node_id, name) for node_id, name in self.timeline.failed.items() if name not in self.tolerated), None)
            if self.failed_leaf is not None:
                self.failed_at = time.monotonic()

    def failed_names(self):
        """Every leaf that failed so far, tolerated ones too, in order."""
        with self.lock:
            return list(self.timeline.failed.values())

    def reason_pending(self):
        """A leaf failed moments ago and its reason has not come in yet."""
        with self.lock:
            return (self.failed_leaf is not None and self.failed_leaf[0] not in self.timeline.reasons
                    and time.monotonic() - self.failed_at < REASON_WAIT)

    def problem(self):
        """Why the run has already failed (a fall, a failed leaf), or None."""
        with self.lock:
            if self.min_pelvis is not None and self.min_pelvis <= MIN_PELVIS_HEIGHT:
                return "the robot fell (pelvis at %.2f m)" % self.min_pelvis
            if self.failed_leaf is not None:
                node_id, name = self.failed_leaf
                reason = self.timeline.reasons.get(node_id)
                return "leaf '%s' failed%s" % (name, ": " + reason if reason else "")
        return None

    def wait_until(self, timeout, condition):
        """Polls condition() (under the lock; it returns (done, trouble, context): trouble a reason
        the run failed or None, context what to add to a failure) until done, for at most timeout s
        of wall time. Returns None once done, else why not: a fall, a failed leaf, the trouble, or
        the timeout."""
        begin = time.monotonic()
        while not rospy.is_shutdown():
            problem = self.problem()
            with self.lock:
                done, trouble, context = condition()
            if problem or trouble:
                if problem and self.reason_pending():
                    time.sleep(0.1)  # the failed leaf's event, on another topic, may still be on the way
                    continue
                return "%s (%s)" % (problem or trouble, context)
            if done:
                return None
            if time.monotonic() - begin > timeout:
                return "not done in %.0f s (%s; behavior finished: %s)" % (timeout, context, self.finished)
            time.sleep(0.2)
        return "shut down"
