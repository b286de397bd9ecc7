# Who may edit the robot's behaviors (behavior_core executor.launch loads this into the executor's
# ~authority). ROS 1 has no authentication: the executor accepts structural edits, field writes,
# loads and saves only from the operator holding its authority lease; everyone else may watch.
# The CLI and the panel ask for the lease when it is free and renew it while they run.
lease_duration: 30.0   # s: a holder silent this long (crashed, unplugged) loses the lease
# Operator ids that may hold the lease (behavior_cli --operator ID, $BEHAVIOR_OPERATOR, else
# user@host). Empty: any id. A list closes the robot to every other client, e.g.
# operators: [alice@lab-laptop, bob@operator-station]
operators: []
