#!/usr/bin/env python3
"""Test-only stand-in for perception: broadcasts each door's lever as a tf frame from the
simulator's ground truth, until the behavior scene perceives it. Behaviors never read ground
truth; this node gives them the frame a scene object would.

Frame `<door>_lever` (e.g. `door_lever`): origin on the panel's approach face at the lever's
spindle, x toward the approach side (the panel's normal), z up, y = z cross x. The frame turns
with the panel. Its x and z come from physical features, so a mirrored door has the mirrored
frame and a mirrored behavior (poses reflected across this frame's x-z plane) opens it.
Frame `<door>_hinge`: the same axes, origin on the hinge axis at the lever's height (where the
perceived door's hinge frame will be): a pull turns the palm about its z.
Geometry follows bullet_sim's door model, with the door's parameters as the simulator drew them
for its seed (SimObjectState.parameter_*); the world file (~world_file) says which doors there are.
"""
import math

import rospy
import tf2_ros
import yaml
from behavior_msgs.msg import SimObjectStateArray
from geometry_msgs.msg import TransformStamped

# bullet_sim/door.h defaults
DEFAULTS = {"width": 0.91, "thickness": 0.045, "frame_depth": 0.14, "lever.height": 1.0}
LATCH_SIDE_INSET = 0.075  # m from the latch-side post to the spindle


def parameter(state, key):
    """The door's parameter as the simulator drew it for this seed, else bullet_sim's default."""
    drawn = dict(zip(state.parameter_name, state.parameter_value))
    return float(drawn[key]) if key in drawn else DEFAULTS[key]


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class LeverFramePublisher:
    def __init__(self):
        with open(rospy.get_param("~world_file")) as f:
            world = yaml.safe_load(f)
        self.doors = {o["name"]: o for o in world.get("objects", []) if o.get("type") == "door"}
        self.world_frame = rospy.get_param("~world_frame", "world")
        self.broadcaster = tf2_ros.TransformBroadcaster()
        self.subscriber = rospy.Subscriber("/sim/ground_truth/objects", SimObjectStateArray, self.on_objects, queue_size=1)

    def on_objects(self, message):
        for state in message.objects:
            door = self.doors.get(state.name)
            if door is None or door.get("opens", "pull") != "pull":
                continue
            hinge_angle = dict(zip(state.joint_name, state.joint_position)).get("hinge", 0.0)
            self.broadcaster.sendTransform([
                self.door_transform(state, door, hinge_angle, message.header.stamp, "_lever", 0.0),
                self.door_transform(state, door, hinge_angle, message.header.stamp, "_hinge", 1.0)])

    def door_transform(self, state, door, hinge_angle, stamp, suffix, at_hinge):
        """The lever frame (at_hinge 0) or the same axes on the hinge axis (at_hinge 1)."""
        width = parameter(state, "width")
        half_depth = parameter(state, "frame_depth") / 2.0
        right = door.get("hinge_side", "right") == "right"
        side = 1.0 if right else -1.0
        opening_sign = 1.0 if right else -1.0  # a pull door's panel turns about +z (right) or -z (left)
        # In the door frame: hinge on the approach face, spindle across the panel from it.
        hinge_x, hinge_y = -half_depth, -side * width / 2.0
        theta = opening_sign * hinge_angle
        reach = (1.0 - at_hinge) * side * (width - LATCH_SIDE_INSET)
        lx = hinge_x - math.sin(theta) * reach
        ly = hinge_y + math.cos(theta) * reach
        lever_yaw = theta + math.pi  # x toward the approach side (-x of the door)
        door_yaw = yaw_of(state.pose.orientation)
        c, s = math.cos(door_yaw), math.sin(door_yaw)
        t = TransformStamped()
        t.header.stamp = stamp
        t.header.frame_id = self.world_frame
        t.child_frame_id = state.name + suffix
        t.transform.translation.x = state.pose.position.x + c * lx - s * ly
        t.transform.translation.y = state.pose.position.y + s * lx + c * ly
        t.transform.translation.z = state.pose.position.z + parameter(state, "lever.height")
        yaw = door_yaw + lever_yaw
        t.transform.rotation.z = math.sin(yaw / 2.0)
        t.transform.rotation.w = math.cos(yaw / 2.0)
        return t


if __name__ == "__main__":
    rospy.init_node("lever_frame_publisher")
    LeverFramePublisher()
    rospy.spin()
