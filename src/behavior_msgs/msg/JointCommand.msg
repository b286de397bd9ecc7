# Joint-space command from a controller to the robot's joint servos (the simulator stands in for them).
# For each named joint the servo applies
#   tau = kp * (position - q) + kd * (velocity - qd) + effort
# clamped to the joint's effort limit. Every array other than `name` is either empty (all zeros)
# or holds one entry per name. A joint keeps its last command until a new one names it;
# joints never commanded get zero torque.
Header header
string[] name
float64[] position  # rad
float64[] velocity  # rad/s
float64[] effort    # N m, feed-forward
float64[] kp        # N m / rad
float64[] kd        # N m s / rad
