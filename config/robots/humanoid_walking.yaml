# Walking pattern generator and balance stabilizer of the simulated 1.67 m / 70 kg humanoid
# (humanoid_wbc: WalkingParameters, BalanceStabilizerParameters). Lengths in m, times in s.
walking:
  # CoM above the soles while walking, from the URDF inertials: 0.907 m (pelvis origin 0.956 m above
  # the soles: humanoid.yaml's home pose at 0.989 m, less the walking posture's 0.033 m).
  com_height: 0.905
  gravity: 9.81
  default_swing_duration: 0.7
  default_transfer_duration: 0.3
  default_swing_height: 0.08
  initial_transfer_duration: 0.6   # first weight shift from standing
  final_transfer_duration: 0.6     # weight back between the feet after the last step
  preview_horizon: 1.6
  nominal_step_width: 0.18         # hips 0.18 m apart, soles below them
  max_step_length: 0.45            # forward/back along the stance sole (Alex: ~0.4 m steps)
  # The stride footstep planners use (WalkAction) at the default timing; the controller checks it
  # (at most max_step_length) and publishes it with its limits on /wbc/walking_limits. 0.4 m strides
  # (the paper's Alex) walk with 0.9 s swings and 0.4 s transfers; at the default timing they fall
  # at the second step (see docs/humanoid_wbc_lab_notes.md).
  planned_step_length: 0.3
  max_step_width: 0.40             # lateral distance to the stance sole
  min_step_width: 0.14             # soles are 0.11 m wide: less and they would touch
  max_step_yaw_deg: 35.0
  max_step_height: 0.15
balance:
  dcm_gain: 3.0                    # 1/s: DCM error decay rate
  offset_leak: 1.0                 # 1/s: CoM correction returns to the plan once balanced
  max_com_offset: 0.05
  max_zmp_offset: 0.08
  zmp_margin: 0.01
  # Sole rectangle in the sole frame (under the ankle): 0.24 x 0.11 m foot, centered 0.03 m ahead.
  sole_front: 0.15
  sole_back: 0.09
  sole_half_width: 0.055
