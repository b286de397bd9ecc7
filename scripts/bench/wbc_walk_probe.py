#!/usr/bin/env python3
"""Walking probe (tuning, and ./bench.sh wbc's open-floor figures; run through wbc_walk_probe.sh):
waits for the controller, walks `--distance` m straight in equal steps of at most `--stride` m
(each landing foot that far ahead of the standing one, the trailing foot closing beside the last:
what the walk-goal planner, turn_walk_turn_planner, plans for a goal straight ahead; --stride 0
takes its planned_step_length from /wbc/walking_limits), with the controller's default timing
unless --swing/--transfer give it per step, and prints one line:

  PROBE stride= distance= fell=0|1 completed=0|1 corrections=N min_pelvis_z= speed= duration=
        command_to_done= left_err= left_yaw= right_err= right_yaw= status_err= still_after=
        plan_end_err=left/right plan_end_yaw=left/right min_width=

speed: pelvis travel over the time between the plan's EXECUTING and COMPLETED statuses (sim time,
as wbc_walk.py); corrections: the corrective steps after the plan (each reports EXECUTING again);
*_err, *_yaw: the soles (tf) against the plan's last steps at the end; plan_end_*: the same 0.5 s
after the plan's last landing, before any corrective step; still_after: from the command to the
pelvis standing still (under 1 cm/s) once COMPLETED; min_width: the narrowest stance. With
--balance-log FILE it also writes /wbc/balance (50 Hz) and the knees as CSV, to see where a fall
starts (which step, sideways or forward, which foot slid)."""
import argparse
import math
import sys

import rospy
import tf2_ros
from behavior_msgs.msg import CommandStatus, Footstep, FootstepPlan, WalkingLimits
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

parser = argparse.ArgumentParser()
parser.add_argument('--distance', type=float, default=2.0)
parser.add_argument('--stride', type=float, default=0.4, help='m; 0: the planners\' planned_step_length')
parser.add_argument('--swing', type=float, default=0.0, help='s per step; 0: the controller default')
parser.add_argument('--transfer', type=float, default=0.0)
parser.add_argument('--swing-height', type=float, default=0.0)
parser.add_argument('--width', type=float, default=0.18, help='m; 0: the controller\'s nominal_step_width')
parser.add_argument('--balance-log', default='')
parser.add_argument('--timeout', type=float, default=60.0)
args = parser.parse_args(rospy.myargv()[1:])

# Sim time: the launch sets /use_sim_time; a node started before that would keep wall time.
while not rospy.has_param('/use_sim_time'):
    import time
    time.sleep(0.1)
rospy.init_node('wbc_walk_probe', anonymous=True)
tf_buffer = tf2_ros.Buffer()
tf2_ros.TransformListener(tf_buffer)
pub = rospy.Publisher('/wbc/footsteps', FootstepPlan, queue_size=1)
statuses = []  # (stamp, status, reason, position_error, orientation_error_deg)
balance_rows = []
knees = {'left_knee': 0.0, 'right_knee': 0.0}
balance_labels = []


def on_status(msg):
    if msg.command_id == 'probe':
        statuses.append((msg.header.stamp.to_sec(), msg.status, msg.reason, msg.position_error,
                         msg.orientation_error_deg))


landing = {'count': 0, 'contact': None, 'after_last': -1, 'soles': None, 'min_width': 1.0}


def on_balance(msg):
    if not balance_labels and msg.layout.dim:
        balance_labels.extend(msg.layout.dim[0].label.split(','))
    row = dict(zip(balance_labels, msg.data))
    # The plan's contacts: count its landings; the soles 0.5 s after the last one are where the
    # plan itself put them (before any corrective step lifts a foot).
    contact = (row['lcontact'], row['rcontact'])
    if landing['contact'] is not None:
        landing['count'] += sum(1 for k in range(2) if landing['contact'][k] == 0 and contact[k] == 1)
        if contact[0] == 1 and contact[1] == 1:
            landing['min_width'] = min(landing['min_width'], abs(row['lsole_y'] - row['rsole_y']))
    landing['contact'] = contact
    if landing['count'] >= planned_steps and landing['soles'] is None:
        landing['after_last'] += 1
        if landing['after_last'] == 25:
            landing['soles'] = (row['lsole_x'], row['lsole_y'], row['lsole_yaw'], row['rsole_x'], row['rsole_y'],
                                row['rsole_yaw'])
    if not args.balance_log:
        return
    balance_rows.append([rospy.Time.now().to_sec()] + list(msg.data) + [knees['left_knee'], knees['right_knee']])


def on_joints(msg):
    for name, position in zip(msg.name, msg.position):
        if name in knees:
            knees[name] = position


planned_steps = 10**6  # set once the plan is made
rospy.Subscriber('/wbc/command_status', CommandStatus, on_status)
rospy.Subscriber('/wbc/balance', Float64MultiArray, on_balance)
if args.balance_log:
    rospy.Subscriber('/joint_states', JointState, on_joints)


def transform(frame):
    return tf_buffer.lookup_transform('world', frame, rospy.Time(0), rospy.Duration(10.0)).transform


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


while pub.get_num_connections() == 0 and not rospy.is_shutdown():
    rospy.sleep(0.1)
rospy.sleep(2.0)  # the start's first weight shift settles
if args.stride <= 0 or args.width <= 0:
    # As the walk-goal planner (turn_walk_turn_planner) plans: the controller's published stride.
    limits = rospy.wait_for_message('/wbc/walking_limits', WalkingLimits, timeout=10.0)
    args.stride = args.stride if args.stride > 0 else limits.planned_step_length
    args.width = args.width if args.width > 0 else limits.nominal_step_width
left, right = transform('left_sole_frame').translation, transform('right_sole_frame').translation
x0, y0 = (left.x + right.x) / 2, (left.y + right.y) / 2
steps = max(1, int(math.ceil(args.distance / args.stride - 1e-9)))
plan = FootstepPlan(command_id='probe', queue_mode=FootstepPlan.QUEUE)
for i in range(1, steps + 2):
    step = Footstep(side=Footstep.LEFT if i % 2 == 1 else Footstep.RIGHT)
    step.sole_pose.header.frame_id = 'world'
    step.sole_pose.pose.position.x = x0 + args.distance * min(1.0, i / steps)
    step.sole_pose.pose.position.y = y0 + (0.5 if step.side == Footstep.LEFT else -0.5) * args.width
    step.sole_pose.pose.orientation.w = 1.0
    step.swing_duration, step.transfer_duration = args.swing, args.transfer
    step.swing_height = args.swing_height
    plan.footsteps.append(step)
planned_steps = len(plan.footsteps)
start = transform('pelvis').translation
sent = rospy.Time.now().to_sec()
pub.publish(plan)
final = (CommandStatus.COMPLETED, CommandStatus.FAILED, CommandStatus.ABORTED)
lowest = start.z
deadline = rospy.Time.now() + rospy.Duration(args.timeout)
while not rospy.is_shutdown() and rospy.Time.now() < deadline and not any(s[1] in final for s in statuses):
    lowest = min(lowest, transform('pelvis').translation.z)
    rospy.sleep(0.02)


def standing_still_at():
    # Sim time at which the pelvis moves less than 1 cm/s over 0.2 s (COMPLETED or later).
    previous = transform('pelvis').translation
    while not rospy.is_shutdown():
        rospy.sleep(0.2)
        now = transform('pelvis').translation
        if math.hypot(now.x - previous.x, now.y - previous.y) < 0.002:
            return rospy.Time.now().to_sec() - 0.2
        previous = now
    return float('nan')


end = transform('pelvis').translation
executing = [s for s in statuses if s[1] == CommandStatus.EXECUTING]
done = [s for s in statuses if s[1] in final]
completed = bool(done) and done[0][1] == CommandStatus.COMPLETED
fell = lowest < 0.8 or (bool(done) and 'fell' in done[0][2])
fields = {'stride': args.stride, 'distance': args.distance, 'fell': int(fell), 'completed': int(completed),
          'corrections': max(0, len(executing) - 1), 'min_pelvis_z': '%.3f' % lowest}
if completed and executing:
    duration = done[0][0] - executing[0][0]
    fields['speed'] = '%.3f' % (math.hypot(end.x - start.x, end.y - start.y) / duration)
    fields['duration'] = '%.2f' % duration
    fields['command_to_done'] = '%.2f' % (done[0][0] - sent)
    for side, name in ((Footstep.LEFT, 'left'), (Footstep.RIGHT, 'right')):
        planned = [s for s in plan.footsteps if s.side == side][-1].sole_pose.pose
        sole = transform(name + '_sole_frame')
        fields[name + '_err'] = '%.3f' % math.hypot(sole.translation.x - planned.position.x,
                                                    sole.translation.y - planned.position.y)
        fields[name + '_yaw'] = '%.1f' % abs(math.degrees(yaw_of(sole.rotation)))
    fields['status_err'] = '%.3f' % done[0][3]
    fields['still_after'] = '%.2f' % (standing_still_at() - sent)
elif done:
    fields['reason'] = '"%s"' % done[0][2]
if landing['soles']:
    lx, ly, lyaw, rx, ry, ryaw = landing['soles']
    last = {s.side: s.sole_pose.pose.position for s in plan.footsteps}
    fields['plan_end_err'] = '%.3f/%.3f' % (math.hypot(lx - last[Footstep.LEFT].x, ly - last[Footstep.LEFT].y),
                                            math.hypot(rx - last[Footstep.RIGHT].x, ry - last[Footstep.RIGHT].y))
    fields['plan_end_yaw'] = '%.1f/%.1f' % (abs(math.degrees(lyaw)), abs(math.degrees(ryaw)))
fields['min_width'] = '%.3f' % landing['min_width']
if args.balance_log and balance_rows:
    with open(args.balance_log, 'w') as out:
        out.write(','.join(['t'] + balance_labels + ['lknee', 'rknee']) + '\n')
        for row in balance_rows:
            out.write(','.join('%.4f' % v for v in row) + '\n')
print('PROBE ' + ' '.join('%s=%s' % kv for kv in fields.items()))
sys.stdout.flush()
