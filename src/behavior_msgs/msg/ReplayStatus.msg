# Where the replay of a recorded run stands (<replay ns>/status, latched, on every change and at 10 Hz).
string bag               # the bag file played back
string executor          # the recorded executor, replayed read-only under <replay ns><executor>
float64 time             # s from the start of the recording
float64 duration         # s, the recording's length
time recorded_stamp      # the recorded time at the replay time
bool playing
float64 rate
uint32 tree_changes      # changes of the recorded tree state in the whole recording
uint32 tree_change_index # changes at or before time
