# Footsteps for the whole-body controller (topic /wbc/footsteps). Status for command_id on
# /wbc/command_status: completed when the last step has landed and the weight is back between the feet.
uint8 OVERRIDE=0   # drop queued steps (the one in the air finishes), then take these
uint8 QUEUE=1      # append after the steps already queued
string command_id
uint8 queue_mode
Footstep[] footsteps
