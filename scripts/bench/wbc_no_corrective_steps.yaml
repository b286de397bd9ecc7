# scripts/bench/wbc.sh: the gait's own speed, without the corrective steps after the plan.
stance_correction: {max_steps: 0}
