# A command for one body part of the whole-body controller (topic /wbc/body_part_command). Commands
# for different parts run at the same time, also while walking. Status for command_id on
# /wbc/command_status.
uint8 LEFT_ARM=0
uint8 RIGHT_ARM=1
uint8 LEFT_HAND=2
uint8 RIGHT_HAND=3
uint8 SPINE=4
uint8 NECK=5
uint8 PELVIS=6
uint8 LEFT_LEG=7
uint8 RIGHT_LEG=8
uint8 part

uint8 JOINTSPACE=0   # joint_positions: one per joint of the part, in the part's joint order (README)
uint8 TASKSPACE=1    # waypoints[0]: goal of the part's control frame, reached in `duration`
uint8 TRAJECTORY=2   # waypoints[i] reached at waypoint_times[i] (s from the start, increasing)
uint8 HOLD=3         # hold what the part has now (in the world when hold_pose_in_world, else jointspace)
uint8 mode

uint8 OVERRIDE=0     # replace the command the part holds (it is reported aborted)
uint8 QUEUE=1        # start after the command the part holds completes
uint8 queue_mode

string command_id
float64[] joint_positions           # rad
geometry_msgs/PoseStamped[] waypoints  # any tf frame, resolved when the command starts
float64[] waypoint_times            # s
float64 duration                    # s, JOINTSPACE and TASKSPACE
bool hold_pose_in_world             # after completion keep the control frame fixed in world (else in the pelvis frame)
float64 position_weight             # 0 = the part's default; relative priority in the whole-body IK
float64 orientation_weight          # 0 = the part's default
float64 position_tolerance          # m; completed within it, failed beyond it (0 = controller default)
float64 orientation_tolerance_deg   # deg; as above
