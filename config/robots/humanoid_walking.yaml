# Walking pattern generator and balance stabilizer of the simulated 1.67 m / 70 kg humanoid
# (humanoid_wbc: WalkingParameters, BalanceStabilizerParameters). Lengths in m, times in s.
walking:
  # CoM above the soles while walking, from the URDF inertials: 0.907 m (pelvis origin 0.956 m above
  # the soles: humanoid.yaml's home pose at 0.989 m, less the walking posture's 0.033 m).
  com_height: 0.905
  gravity: 9.81
  # Step timing (issue 17, 2 m walks in 0.4 m strides with the stiffer walking_gains of
  # humanoid_wbc.yaml, 3 runs each, lab notes): 0.7 s swings with 0.1 - 0.3 s transfers walk 3 of 3;
  # 0.65 s swings fell in 3 of 3 (the feet yaw 7 - 19 deg and the stance narrows), 0.6 s in 2 of 2
  # (kp 3000 standing too).
  # 0.1 s of transfer: the gait's 2 m speed 0.35+ m/s (0.15 s: 0.348; was 0.20 in 0.3 m strides
  # at 0.7 / 0.3 s).
  default_swing_duration: 0.7
  default_transfer_duration: 0.1
  default_swing_height: 0.08
  # First weight shift from standing (before the first lift-off) and the weight back between the
  # feet after the last step (the corrective steps have both). The walking gtests bound them: the
  # planned ZMP stays in the support polygon (random plans) and the preview tracks its reference
  # within 6 cm only with the first at 0.6 s; the last at 0.4 s (was 0.6) passes both and walked
  # 3 of 3; at 0.3 s the planned ZMP left the support polygon in 3 of 60 random plans.
  initial_transfer_duration: 0.6
  final_transfer_duration: 0.4
  preview_horizon: 1.6
  nominal_step_width: 0.18         # hips 0.18 m apart, soles below them
  max_step_length: 0.45            # forward/back along the stance sole (Alex: ~0.4 m steps)
  # The stride footstep planners use (WalkAction) at the default timing; the controller checks it
  # (at most max_step_length) and publishes it with its limits on /wbc/walking_limits. 0.4 m (the
  # paper's Alex) at the default timing with the walking_gains (humanoid_wbc.yaml); with the
  # standing gains the stance feet slid 2 - 7 cm a step and 0.4 m strides fell or needed 6
  # corrective steps (see docs/humanoid_wbc_lab_notes.md).
  planned_step_length: 0.4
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
