#!/usr/bin/env python3
"""Helper of scripts/bench/wbc.sh: waits for the controller, walks 0.9 m straight (0.3 m strides,
the planners' stride, default timing; the door is 1.3 m ahead) and prints the walking speed:
pelvis travel over the time between the plan's EXECUTING and COMPLETED statuses (sim time), or 0
when it fails or the robot falls. wbc.sh turns the corrective steps off: this is the gait's speed."""
import math
import sys

import rospy
import tf2_ros
from behavior_msgs.msg import CommandStatus, Footstep, FootstepPlan

rospy.init_node('wbc_walk_bench', anonymous=True)
tf_buffer = tf2_ros.Buffer()
tf2_ros.TransformListener(tf_buffer)
pub = rospy.Publisher('/wbc/footsteps', FootstepPlan, queue_size=1)
events = {}


def on_status(msg):
    if msg.command_id == 'bench_walk' and msg.status not in events:
        events[msg.status] = (msg.header.stamp.to_sec(), msg.reason)


rospy.Subscriber('/wbc/command_status', CommandStatus, on_status)


def pose(frame):
    return tf_buffer.lookup_transform('world', frame, rospy.Time(0), rospy.Duration(10.0)).transform.translation


while pub.get_num_connections() == 0 and not rospy.is_shutdown():
    rospy.sleep(0.1)
rospy.sleep(2.0)  # the start's first weight shift settles
left, right = pose('left_sole_frame'), pose('right_sole_frame')
x0, y0 = (left.x + right.x) / 2, (left.y + right.y) / 2
plan = FootstepPlan(command_id='bench_walk', queue_mode=FootstepPlan.QUEUE)
steps = 3
distance = 0.9
for i in range(1, steps + 2):
    side = Footstep.LEFT if i % 2 == 1 else Footstep.RIGHT
    step = Footstep(side=side)
    step.sole_pose.header.frame_id = 'world'
    step.sole_pose.pose.position.x = x0 + distance * min(1.0, i / steps)
    step.sole_pose.pose.position.y = y0 + (0.09 if side == Footstep.LEFT else -0.09)
    step.sole_pose.pose.orientation.w = 1.0
    plan.footsteps.append(step)
start = pose('pelvis')
pub.publish(plan)
deadline = rospy.Time.now() + rospy.Duration(60.0)
while not rospy.is_shutdown() and rospy.Time.now() < deadline and \
        not any(s in events for s in (CommandStatus.COMPLETED, CommandStatus.FAILED, CommandStatus.ABORTED)):
    rospy.sleep(0.05)
end = pose('pelvis')
if CommandStatus.COMPLETED in events and CommandStatus.EXECUTING in events and end.z > 0.8:
    duration = events[CommandStatus.COMPLETED][0] - events[CommandStatus.EXECUTING][0]
    print('%.3f' % (math.hypot(end.x - start.x, end.y - start.y) / duration))
else:
    print('0')
    sys.stderr.write('wbc walk bench: walk did not complete upright %s\n' % events)
