# Whole-body controller of the simulated humanoid (humanoid_wbc, private ~ of the wbc node).
# Walking and balance parameters live in humanoid_walking.yaml; "lab notes" below: docs/humanoid_wbc_lab_notes.md.
control_period: 0.002          # s; one tick per /joint_states message (500 Hz)
gravity_compensation: true     # feed-forward gravity torques (feet carry the weight by support share)
# Share of the planned CoM acceleration in the soles' force of that feed-forward (the force leans
# as the CoM sways). 1 removes the stance hip rolls' 0.8 deg sag (swing feet then land 0.2 cm
# instead of 1.7 cm inward) but makes the lateral sway grow: 2 m walks fell at 0.8 m (lab notes).
floor_force_acceleration: 0.0
velocity_feedforward: true     # the IK's joint rates as the servos' velocity targets
# The swing legs' inertial torques (point-mass links, planned accelerations filtered over 20 ms)
# added to the feed-forward: swing feet then land 0 - 0.3 cm from their command along the step,
# was up to 2.6 cm short (lab notes). share 0: off.
swing_inertia_feedforward: {share: 1.0, filter: 0.02}
ankle_sway_damping: 0.0        # N m s/rad per stance ankle on the measured CoM sway rate (off: it tips the stance foot while stepping)
# Servo gains by joint-name substring, first match wins. They respect the simulator's 1 kHz
# explicit-servo stability bound (kd * dt < inertia of the joint's child links): the foot is
# light, so the ankles keep a small kd (more makes the feet chatter and slide), and hips and knees
# stay at the sim's hold gains (kd 60 there made the robot spin on its feet when shifting weight;
# kp 3000 landed 0.3 m strides within 1 cm, but the robot fell after pulling the door open in 3 of
# 5 runs). The ankles are stiffer than the sim's: near m g h (~650 N m/rad) the body sways on them.
gains:
  - {match: hip, kp: 1500.0, kd: 40.0}
  - {match: knee, kp: 1500.0, kd: 40.0}
  - {match: ankle, kp: 2000.0, kd: 10.0}
  - {match: spine, kp: 1000.0, kd: 30.0}
  - {match: shoulder, kp: 200.0, kd: 4.0}
  - {match: elbow, kp: 150.0, kd: 2.0}
  - {match: wrist, kp: 20.0, kd: 0.1}
  - {match: neck, kp: 30.0, kd: 0.3}
  - {match: "", kp: 0.5, kd: 0.002}     # fingers
# Gains of the joints they match while footstep plans walk (the others keep theirs), blended in and
# out with walking_posture's blend_time. At the standing gains the stance feet slid back 2 - 7 cm
# a step on 0.4 m strides (the swing leg's push and the load coming on the landing foot), steps
# landed 3 - 8 cm short, 2 m plans ended 30 - 40 cm short and 0.4 m strides fell or took 6
# corrective steps. Hips and knees at kp 3000: slides under 0.5 cm, steps 2 cm short, 2 m plans
# end 10 - 15 cm short, 2 corrective steps (3 of 3 runs at each timing tried). kp 4500 / kd 50
# landed within 1.5 cm but fell in the first corrective step (6 of 7 runs); ankles at kp 3000
# as well fell (1 run).
# Standing keeps the gains above (kp 3000 standing made the robot fall after the door pull).
walking_gains:
  - {match: hip, kp: 3000.0, kd: 40.0}
  - {match: knee, kp: 3000.0, kd: 40.0}
# Idle posture of the arms, hands, spine and neck, the pose held until physics runs, and the
# IK's posture reference (the legs follow the feet and the CoM). As humanoid.yaml's home pose.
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
ik:
  damping: 1.0e-4
  posture_weight: 1.0e-3
  iterations: 1
# IK weights (relative priorities); a command's nonzero weights replace its part's defaults.
# Balance (feet, CoM, pelvis) outweighs the arms by 100x or more, so an unreachable hand goal
# stretches the arm without pulling the body off balance.
weights:
  sole: 3000.0
  sole_orientation: 1000.0
  com: 1000.0
  pelvis_height: 300.0
  pelvis_orientation: 1000.0
  left_arm: {position: 10.0, orientation: 3.0}
  right_arm: {position: 10.0, orientation: 3.0}
  spine: {position: 0.0, orientation: 10.0}
  neck: {position: 0.0, orientation: 10.0}
  pelvis: {position: 300.0, orientation: 1000.0}
  left_leg: {position: 3000.0, orientation: 1000.0}
  right_leg: {position: 3000.0, orientation: 1000.0}
# Completion of commands (a command's nonzero tolerances replace these).
tolerance:
  position: 0.005              # m
  orientation_deg: 1.0
  joint_deg: 2.0               # jointspace: the largest joint error
  hand_joint_deg: 90.0         # fingers stop on what they hold: a closed grasp completes
settle_time: 1.0               # s after the duration to get within tolerance, else failed
default_speed: 0.25            # m/s or rad/s for commands with duration 0
min_duration: 0.3              # s
status_period: 0.1             # s between repeated reports: executing, queued, and 2 s after the end
taskspace_integral_gain: 2.0   # 1/s: outer loop on the measured hand error after the motion
max_taskspace_correction: 0.03 # m
com_velocity_filter: 0.02      # s
# CoM lean feedback through the joint servos (model CoM -= gain * lean + damping * lean rate,
# the lean measured relative to the soles in contact): what keeps walking upright.
com_feedback: {gain: 1.0, damping: 0.1, max: 0.05}
# Each swing foot can aim at its planned floor pose from where the stance foot really is (the legs
# put the feet where the model has them only relative to each other), the correction blended in
# over blend_time of the swing. Off: each foot's landing error is carried by the next steps. On,
# it also carries the legs' own landing bias into the stance width (1.7 cm narrower per foot) and
# 2 m walks fell (lab notes); it needs that bias learned first.
swing_aim: {from_measured_stance: false, blend_time: 0.3}
# While walking the pelvis goes pelvis_drop lower than standing (knees 0.9 instead of 0.7 rad),
# blended over blend_time as the walk starts and ends: the trailing knee then stays bent on 0.4 m
# strides (they fell at the standing height).
walking_posture: {pelvis_drop: 0.033, blend_time: 0.6}
# Corrective steps after each footstep plan (humanoid_wbc StanceCorrection): the feet land where
# the legs put them relative to each other, and that error sums over a plan (2 m of 0.2 m steps
# ended 3 - 14 cm off). Once the weight is back between the feet, the foot furthest from its last
# planned pose steps to it (a foot's next correction aims past by what its last one missed), until
# both are within the tolerances or max_steps are spent. Measured: 2 - 4 steps end 2 m, a 90 deg
# turn and a 0.3 m side step within 0.3 - 1.9 cm and 1.4 deg (lab notes). max_steps 0: off.
# Tolerances: the issue's 2 cm / 3 deg at the end (corrective steps only for a foot off by more),
# less a margin for the feet settling after the controller measured them (was 1 cm / 1.5 deg).
stance_correction: {max_steps: 6, position_tolerance: 0.018, yaw_tolerance_deg: 2.5, max_aim_offset: 0.03, max_aim_offset_yaw_deg: 3.0}
# A fall (pelvis this low above the soles, or tilted this far) fails every running command with
# the reason, and footstep plans are refused until the robot is up again.
fall: {pelvis_height: 0.6, tilt_deg: 45.0}
leg_weight_shift_time: 1.0     # s: a leg command first moves the CoM over the other foot
# Holding a door (lab notes, issue 19): pulling a door whose panel the robot's own body stops,
# the IK followed the hand's goal with the arm, the spine and the body, the hand pushed with
# 100 - 400 N, the feet slipped 10 - 20 deg in yaw, the body tilted back 5 - 8 deg, and letting
# go of the lever threw it over backward (4 of 10 seeds). Each hand's IK goal now stays within
# max_goal_lead of the measured hand (m): no fall on 20 seeds (0.05 m held the door back, which
# then opened less than 30 deg on more seeds). max_joint_error (rad, shoulders and elbows; 0: off)
# can bound their servo errors as well (0.15 with the wrists: the lever no longer turned).
arm_compliance: {max_goal_lead: 0.08, max_joint_error: 0.0}
# The CoM reference can lean against the hands' external forces (estimated from the arms' measured
# torques): share of the ZMP shift F h / (m g) compensated, forces below deadband (N) ignored,
# filter (s) and max (m) of the offset; off while walking. Off (share 0): the estimate reads
# 30 - 45 N while the lever turns (the lever's spring needs ~7 N), the body leaned back 4 cm and
# the hand lost the lever's orientation (Turn lever failed on 4 of 20 seeds; lab notes).
hand_force_compensation: {share: 0.0, deadband: 10.0, filter: 0.3, max: 0.04}
balance_enabled: false        # the stabilizer destabilizes standing on these servos (see docs/humanoid_wbc_lab_notes.md)
