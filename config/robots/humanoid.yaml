# Parameters of the simulated humanoid, loaded into the sim node's private namespace (~robot/...).
urdf: humanoid.urdf            # relative to this file
base_link: pelvis              # floating base
# Standing pose: knees bent 0.7 rad (pelvis 0.99 m above the soles) keep the ankles away from
# their limits and the trailing knee bent on 0.3 m strides (at 0.5 rad it nearly straightened and
# 0.3 m strides fell). Walking lowers the pelvis 3.3 cm more (humanoid_wbc.yaml walking_posture).
# Standing at 0.9 rad, the door behaviors' pull went out of the arm's reach.
home_pose:
  left_hip_pitch: -0.35
  left_knee: 0.7
  left_ankle_pitch: -0.35
  right_hip_pitch: -0.35
  right_knee: 0.7
  right_ankle_pitch: -0.35
  left_shoulder_roll: 0.15
  right_shoulder_roll: -0.15
  left_elbow: -0.4
  right_elbow: -0.4
# Joint-hold gains of the stand-in controller (joint_hold node), by joint-name substring; first
# match wins. They respect the 1 kHz explicit-servo stability bound kd * dt < link inertia.
hold_gains:
  - {match: hip, kp: 1500.0, kd: 40.0}
  - {match: knee, kp: 1500.0, kd: 40.0}
  - {match: ankle, kp: 800.0, kd: 15.0}
  - {match: spine, kp: 1000.0, kd: 30.0}
  - {match: shoulder, kp: 200.0, kd: 4.0}
  - {match: elbow, kp: 150.0, kd: 2.0}
  - {match: wrist, kp: 20.0, kd: 0.1}
  - {match: neck, kp: 30.0, kd: 0.3}
  - {match: "", kp: 0.5, kd: 0.002}     # fingers
# Head stereo camera (ZED X Mini-like); the simulator renders the left eye as the color camera.
head_camera:
  frame: head_camera_left_optical_frame
  width: 320
  height: 180
  horizontal_fov_deg: 110.0
  rate: 10.0
  min_range: 0.1
  max_range: 12.0
  # Stereo depth noise: sigma_z = z^2 * disparity_sigma / (f * baseline), f scaled to the resolution.
  baseline: 0.05
  disparity_sigma_px: 0.15
  full_res_width: 1280
  full_res_height: 720
# Grasps: while a hand's closing joints are commanded past close_threshold (mean, rad) and one of
# its links touches a small object or a door lever, the simulator holds the object with a fixed
# constraint at the contact, as simulators commonly do for multi-finger grasps. The constraint's
# force is bounded by max_force, so a held lever turns, a held door resists, and an object pulled
# harder than the grip slips; it lets go past slip_distance or when the command opens the hand.
# Contact with any listed link starts a grasp; the object is fixed to the first (the palm).
grasp:
  close_threshold: 0.8
  open_threshold: 0.4
  max_force: 150.0           # N (and N m) the grip transmits per constraint axis
  max_object_mass: 5.0       # kg; heavier bodies are pushed, not held
  slip_distance: 0.03        # m
  hands:
    - name: left
      links: [left_hand, left_index_link, left_middle_link, left_ring_link, left_pinky_link, left_thumb_base, left_thumb_link]
      closing_joints: [left_index_flex, left_middle_flex, left_ring_flex, left_pinky_flex]
    - name: right
      links: [right_hand, right_index_link, right_middle_link, right_ring_link, right_pinky_link, right_thumb_base, right_thumb_link]
      closing_joints: [right_index_flex, right_middle_flex, right_ring_flex, right_pinky_flex]
