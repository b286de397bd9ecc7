# One step of a footstep plan for the whole-body controller.
uint8 LEFT=0
uint8 RIGHT=1
uint8 side
# Where the sole frame (<side>_sole_frame) lands, in any tf frame (resolved by the controller when
# the plan arrives). Only x, y, z and the yaw of the orientation are used.
geometry_msgs/PoseStamped sole_pose
float64 swing_duration     # s; 0 = the robot's default
float64 transfer_duration  # s of double support before this step; 0 = the robot's default
float64 swing_height       # m; 0 = the robot's default
