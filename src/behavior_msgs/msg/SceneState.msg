# The behavior scene as the robot holds it: its persistent detections and its privileged objects
# (the executor's scene provider publishes it, latched, on <executor>/scene/state at 2 Hz).
std_msgs/Header header
SceneDetection[] detections
SceneObjectStatus[] objects
