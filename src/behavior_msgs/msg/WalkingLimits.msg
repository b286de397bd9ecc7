# The whole-body controller's step limits and default step timing (topic /wbc/walking_limits,
# latched). The controller owns these values (its ~walking/* parameters); footstep planners on the
# behavior side read them from this topic and plan nothing until it has arrived.
float64 max_step_length            # m, forward/back offset of the landing sole along the stance sole
float64 planned_step_length        # m, the stride planners use at the default timing (<= max_step_length)
float64 max_step_width             # m, lateral distance of the landing sole from the stance sole
float64 min_step_width             # m
float64 nominal_step_width         # m, lateral distance between the soles when standing
float64 max_step_yaw_deg           # deg, yaw change of one step relative to the stance sole
float64 default_swing_duration     # s, a step's swing when a plan gives none
float64 default_transfer_duration  # s, double support before each step when a plan gives none
float64 leg_weight_shift_time      # s the weight takes to move off a leg before a leg command moves it
