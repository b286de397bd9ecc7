#!/usr/bin/env python3
"""Test-only stand-in for perception: broadcasts the named objects (~objects, e.g. [ball_1]) as tf
frames from the simulator's ground truth, until the behavior scene perceives them. Behaviors never
read ground truth; this node gives them the frame a scene object would.

Frame `<name>`: origin at the object's origin (a ball's center), axes those of ~world_frame, since
a ball's own orientation means nothing to a grasp and it spins as it rolls.
"""
import rospy
import tf2_ros
from behavior_msgs.msg import SimObjectStateArray
from geometry_msgs.msg import TransformStamped


class ObjectFramePublisher:
    def __init__(self):
        self.names = set(rospy.get_param("~objects"))
        self.world_frame = rospy.get_param("~world_frame", "world")
        self.broadcaster = tf2_ros.TransformBroadcaster()
        self.last_stamp = None
        self.subscriber = rospy.Subscriber("/sim/ground_truth/objects", SimObjectStateArray, self.on_objects, queue_size=1)

    def on_objects(self, message):
        if message.header.stamp == self.last_stamp:  # tf2 drops repeated stamps with a warning
            return
        self.last_stamp = message.header.stamp
        for state in message.objects:
            if state.name not in self.names:
                continue
            t = TransformStamped()
            t.header.stamp = message.header.stamp
            t.header.frame_id = self.world_frame
            t.child_frame_id = state.name
            t.transform.translation.x = state.pose.position.x
            t.transform.translation.y = state.pose.position.y
            t.transform.translation.z = state.pose.position.z
            t.transform.rotation.w = 1.0
            self.broadcaster.sendTransform(t)


if __name__ == "__main__":
    rospy.init_node("object_frame_publisher")
    ObjectFramePublisher()
    rospy.spin()
