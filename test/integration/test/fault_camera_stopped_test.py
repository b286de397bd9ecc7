#!/usr/bin/env python3
"""Fault injection: the head camera stops while the behavior waits. Asserts that the scene's
object reports stale with its age (~scene/state), that the condition needing fresh points fails
with the cloud's age, automatic execution stopping there, and that once the camera streams again
and the operator runs the setup again (the ball's detection was lost with the images), the object is
ready and the condition passes.""" 
import sys
import unittest

import rospy
import rostest
from behavior_msgs.msg import SceneState, TreeSnapshot
from std_srvs.srv import SetBool
from fault_test_support import EXECUTOR, LeafLogs, cli, leaf_status, wait


class CameraStopped(unittest.TestCase):
    def test_objects_go_stale_conditions_say_why_and_both_recover(self):
        objects = {}
        rospy.Subscriber(EXECUTOR + "/scene/state", SceneState,
                         lambda state: objects.update({o.name: o for o in state.objects}), queue_size=5)
        leaves = LeafLogs()
        hold, seen = leaf_status("Hold")["id"], leaf_status("Yellow ball seen")["id"]
        cli("auto", "on")
        wait(lambda: leaves.has(hold, TreeSnapshot.STATUS_EXECUTING), 120.0, "the behavior to reach 'Hold'")
        wait(lambda: "yellow_ball" in objects and objects["yellow_ball"].ready, 5.0, "the object in the scene's state")
        rospy.wait_for_service("/head_camera/set_streaming", 10.0)
        camera = rospy.ServiceProxy("/head_camera/set_streaming", SetBool)
        camera(False)

        wait(lambda: "yellow_ball" in objects and not objects["yellow_ball"].ready, 10.0, "the object to go stale")
        stale = objects["yellow_ball"]
        rospy.loginfo("fault_camera_stopped: %s (age %.2f s)", stale.reason, stale.age)
        self.assertIn("stale for", stale.reason)
        self.assertGreater(stale.age, 1.0)
        wait(lambda: leaves.has(seen, TreeSnapshot.STATUS_FAILED), 30.0, "the condition to fail")
        reasons = " | ".join(leaves.logs.get(seen, []))
        self.assertIn("camera cloud is", reasons)
        self.assertIn("old", reasons)
        wait(lambda: leaves.automatic is False, 5.0, "automatic execution to stop")

        # The ball's detection was lost with the images: the object says so until it is set up again.
        wait(lambda: "is lost" in objects["yellow_ball"].reason, 10.0, "the object's detection to be lost")
        camera(True)
        cli("reset-failures")
        cli("next", "1")  # set it up again, on the new detection
        cli("auto", "on")
        wait(lambda: leaves.automatic is False, 60.0, "the setup, the wait and the condition to run again")
        self.assertTrue(objects["yellow_ball"].ready, objects["yellow_ball"].reason)
        self.assertFalse(leaf_status("Yellow ball seen")["hasFailed"], " | ".join(leaves.logs.get(seen, [])))


if __name__ == "__main__":
    rospy.init_node("fault_camera_stopped_test")
    rostest.rosrun("integration_tests", "fault_camera_stopped", CameraStopped, sys.argv)
