#!/usr/bin/env bash
# ./bench.sh trials: seeded episodes of the paper's tasks (rosrun integration_tests trials), run
# after the workspace is built and sourced: TRIALS_EPISODES (20) episodes of each of TRIALS_TASKS
# (the door traversals and the ball carry), each on its own ROS master, headless, with the world's
# randomized start pose and door or table parameters. Writes docs/trials.md (tables, plots) and
# docs/trials.csv and prints BENCH trial_success_rate / trial_time_s / trial_phase_s lines. About
# 50 s of wall time per door episode and 65 s per carry episode on 2 cores.
set -eo pipefail
tasks=${TRIALS_TASKS:-door_right_pull,door_left_pull,ball_beside_robot}
rosrun integration_tests trials --tasks "$tasks" --episodes "${TRIALS_EPISODES:-20}" \
  ${TRIALS_KEEP:+--keep "$TRIALS_KEEP"} || true  # failed episodes are figures, not errors
