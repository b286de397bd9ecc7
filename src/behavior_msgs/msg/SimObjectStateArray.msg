# Ground truth of every world object (and the robot base as "robot"). Tests and scoring only.
Header header
SimObjectState[] objects
