#!/usr/bin/env python3
"""Occupancy on the simulator, with the real camera and scene: a person stands in the doorway between
two posts (/sim/add_object). RegionClearCondition on the doorway fails with the occupied voxels, the
occupancy cube list on ~scene/occupancy shows them, and the walk through the doorway is refused for
the step that would swing through them, nothing sent to the controller. Once the person is removed
the camera's rays through the doorway clear it: the check passes within seconds and the robot walks
through (ground truth, read by this test only)."""
import sys
import time
import unittest

import rospy
import rostest
from behavior_msgs.srv import SimAddObject, SimRemoveObject
from behavior_msgs.msg import FootstepPlan
from visualization_msgs.msg import Marker
from behavior_run_watch import BehaviorRunWatch
from fault_test_support import EXECUTOR, LeafLogs, cli, leaf_status, wait

CHECK, WALK = "Doorway clear", "Walk through"
DOORWAY = ((0.7, 1.3), (-0.35, 0.35), (0.4, 1.6))  # the condition's box in world


class Occupancy:
    def __init__(self):
        self.marker = None
        rospy.Subscriber(EXECUTOR + "/scene/occupancy", Marker, self.on_marker, queue_size=1)

    def on_marker(self, marker):
        self.marker = marker

    def in_doorway(self):
        if self.marker is None:
            return 0
        return sum(1 for p in self.marker.points
                   if all(low <= v <= high for v, (low, high) in zip((p.x, p.y, p.z), DOORWAY)))


def ready_to_look():
    try:
        return leaf_status("Look at the doorway").get("canExecute")
    except AssertionError:  # the executor or the behavior is not up yet
        return False


class RegionClearPerson(unittest.TestCase):
    def run_from(self, leaves, index, leaf_id):
        """Runs the behavior from leaf `index` until automatic execution stops; returns the lines the
        leaf `leaf_id` (which has not run before) logged."""
        seen = len(leaves.logs.get(leaf_id, []))
        cli("reset-failures")
        cli("next", str(index))
        cli("auto", "on")
        logged = lambda: any("voxel" in line or "occupancy" in line or "walking" in line or "cannot" in line
                             for line in leaves.logs.get(leaf_id, [])[seen:])
        wait(lambda: logged() and leaves.automatic is False, 60.0, "the run from leaf %d" % index)
        return leaves.logs[leaf_id][seen:]

    def test_a_person_in_the_doorway_blocks_the_check_and_the_walk_until_removed(self):
        leaves = LeafLogs()
        watch = BehaviorRunWatch()
        occupancy = Occupancy()
        plans = []
        rospy.Subscriber("/wbc/footsteps", FootstepPlan, plans.append, queue_size=10)
        rospy.wait_for_service("/sim/add_object", 60.0)
        add = rospy.ServiceProxy("/sim/add_object", SimAddObject)
        remove = rospy.ServiceProxy("/sim/remove_object", SimRemoveObject)
        # The room behind the doorway: its wall ends the rays through the doorway within the map's range
        # (a ray with no return clears nothing: stereo gives none on textureless surfaces too).
        reply = add(description="{name: back_wall, type: box, size: {x: 0.1, y: 3.0, z: 2.5}, mass: 0.0, "
                                "pose: {x: 3.2, y: 0.0, z: 1.25}}")
        self.assertTrue(reply.success, reply.message)
        reply = add(description="{name: blocker, type: person, pose: {x: 1.0, y: 0.0}}")
        self.assertTrue(reply.success, reply.message)
        wait(ready_to_look, 90.0, "the behavior to be loaded and the controller to listen")
        check_id, walk_id = leaf_status(CHECK)["id"], leaf_status(WALK)["id"]
        wait(lambda: occupancy.in_doorway() > 10, 60.0, "the person's voxels on ~scene/occupancy")

        lines = self.run_from(leaves, 0, check_id)
        self.assertTrue(leaf_status(CHECK)["hasFailed"], lines)
        self.assertTrue(any("occupied voxels in the box (at most 0)" in line for line in lines), lines)

        lines = self.run_from(leaves, 2, walk_id)
        self.assertTrue(leaf_status(WALK)["hasFailed"], lines)
        self.assertTrue(any("would swing through" in line and "occupied voxels" in line for line in lines), lines)
        self.assertEqual(plans, [], "a refused walk sent footsteps")

        reply = remove(name="blocker")
        self.assertTrue(reply.success, reply.message)
        removed = time.monotonic()
        wait(lambda: occupancy.in_doorway() == 0, 10.0, "the doorway's voxels to clear on ~scene/occupancy")
        rospy.loginfo("region_clear_person: the map's doorway voxels cleared %.1f s after the person was removed "
                      "(the cube list is published at 2 Hz)", time.monotonic() - removed)
        cli("reset-failures")
        cli("next", "1")
        cli("auto", "on")
        wait(lambda: watch.finished or leaf_status(CHECK)["hasFailed"] or leaf_status(WALK)["hasFailed"], 90.0,
             "the check and the walk through the doorway")
        # Snapshots repeat a leaf's earlier lines: its latest result is its last one.
        last = [line for line in leaves.logs[check_id] if "voxel" in line][-1]
        self.assertFalse(leaf_status(CHECK)["hasFailed"], last)
        self.assertIn("no occupied voxel", last)
        self.assertFalse(leaf_status(WALK)["hasFailed"], leaves.logs.get(walk_id))
        self.assertEqual(len(plans), 1)
        with watch.lock:
            robot = watch.objects["robot"].pose.position
        self.assertGreater(robot.x, 1.6, "the robot did not get through the doorway")
        self.assertGreater(watch.min_pelvis, 0.6, "the robot fell")


if __name__ == "__main__":
    rospy.init_node("region_clear_person_test")
    rostest.rosrun("integration_tests", "region_clear_person", RegionClearPerson, sys.argv)
