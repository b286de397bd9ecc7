# Simulator ground truth of one world object. For tests and scoring only: behaviors must perceive.
string name
string type                     # box, ball, cylinder, capsule, table, bin, door, ...
geometry_msgs/Pose pose         # body origin in the world frame (a door: its frame origin)
geometry_msgs/Twist twist       # world frame; zero for static bodies
string[] joint_name             # articulated objects (doors: hinge, lever)
float64[] joint_position        # rad
bool latched                    # doors: the latch holds the panel
string held_by                  # the robot hand holding it ("left", "right"), "" if none
# The object's numeric description parameters as this seed drew them (door: width, closer.stiffness,
# lever.height, ...; nested keys joined by '.'), so tests and scoring compare against the real world.
string[] parameter_name
float64[] parameter_value
