"""What the fault-injection tests share: behavior_cli as an operator, the executor's snapshots by
node id, waiting on a condition with a timeout, and SIGKILL of a ROS node by name."""
import json
import os
import signal
import subprocess
import time
import xmlrpc.client

import rosgraph
import rosnode
import rospy
from behavior_msgs.msg import TreeSnapshot

EXECUTOR = "/behavior_executor"


def cli(*args):
    result = subprocess.run(["rosrun", "behavior_core", "behavior_cli", "--operator", "fault_test"] + list(args),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=60)
    if result.returncode != 0:
        # A negative code is the signal that ended it (a crash prints nothing of its own).
        how = ("killed by %s" % signal.Signals(-result.returncode).name if result.returncode < 0
               else "exit %d" % result.returncode)
        raise AssertionError("behavior_cli %s (%s): %s" % (" ".join(args), how, result.stdout))
    return result.stdout


class LeafLogs:
    """The executor's snapshots as this test needs them: statuses and log lines by node id (ids are
    stable; a passive subscriber that joins late never gets the names of nodes that do not change)."""

    def __init__(self):
        self.status, self.logs = {}, {}
        self.automatic = None
        self.stamp = None
        rospy.Subscriber(EXECUTOR + "/tree_state", TreeSnapshot, self.on_tree, queue_size=10)

    def on_tree(self, snapshot):
        for payload in snapshot.full_payloads:
            self.logs.setdefault(payload.id, []).extend(entry.text for entry in payload.log)
        for node_id, bits in zip(snapshot.ids, snapshot.status_bits):
            self.status[node_id] = bits
        self.automatic = snapshot.automatic_execution
        self.stamp = snapshot.stamp.to_sec()

    def has(self, node_id, bit):
        return bool(self.status.get(node_id, 0) & bit)


def leaf_status(name):
    for leaf in json.loads(cli("status"))["leaves"]:
        if leaf["name"] == name:
            return leaf
    raise AssertionError("no leaf '%s'" % name)


def wait(condition, timeout, what):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline or rospy.is_shutdown():
            raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))
        time.sleep(0.02)


def kill_node(name):
    """SIGKILL the process of the ROS node `name` (its pid from the node's own XML-RPC API)."""
    uri = rosnode.get_api_uri(rosgraph.Master("/fault_test"), name)
    pid = xmlrpc.client.ServerProxy(uri).getPid("/fault_test")[2]
    os.kill(pid, signal.SIGKILL)
