# Parameters of the simulated humanoid, loaded into the sim node's private namespace (~robot/...).
urdf: humanoid.urdf            # relative to this file
base_link: pelvis              # floating base
# Standing pose: slightly bent knees keep the ankles away from their limits.
home_pose:
  left_hip_pitch: -0.25
  left_knee: 0.5
  left_ankle_pitch: -0.25
  right_hip_pitch: -0.25
  right_knee: 0.5
  right_ankle_pitch: -0.25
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
