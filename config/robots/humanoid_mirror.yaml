# How a joint angle moves to the other side when a behavior is mirrored left <-> right
# (behavior_tool mirror, the executor's ~mirror_node). For each joint group, in the order the
# body-part commands use, the sign the angle takes: the URDF gives both sides the same axes, so
# roll and yaw joints change sign and pitch joints keep it; the hands' axes are mirrored already.
joint_groups:
  # shoulder_pitch, shoulder_roll, shoulder_yaw, elbow, wrist_yaw, wrist_pitch, wrist_roll
  arm: [1, -1, -1, 1, -1, 1, -1]
  # thumb_rotation, thumb_flex, index_flex, middle_flex, ring_flex, pinky_flex
  hand: [1, 1, 1, 1, 1, 1]
  # hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll
  leg: [-1, -1, 1, 1, 1, -1]
  # spine_yaw, spine_pitch, spine_roll (one spine: mirroring reflects it in place)
  spine: [-1, 1, -1]
  # neck_yaw, neck_pitch
  neck: [-1, 1]
