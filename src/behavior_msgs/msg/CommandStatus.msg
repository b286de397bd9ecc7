# Progress of one whole-body controller command (topic /wbc/command_status), published on every
# change and at 10 Hz while executing.
uint8 QUEUED=0
uint8 EXECUTING=1
uint8 COMPLETED=2
uint8 FAILED=3
uint8 ABORTED=4
Header header
string command_id
uint8 status
float64 position_error          # m, achieved (or remaining) error of the control frame
float64 orientation_error_deg   # deg
string reason                   # why it failed or was aborted; empty otherwise
# When the controller expects to finish this command, on its clock (sim time in simulation),
# counting what it adds on its own (weight shifts, corrective steps); zero when it cannot tell.
# Callers time out against this instead of modelling the controller's internals.
time expected_completion
