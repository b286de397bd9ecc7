# One execution event of the robot's executor (~leaf_events), as it happens: a leaf started or ended,
# automatic execution stopped at a failed leaf, or ran to the end of the behavior. Every leaf appears,
# also one that starts and ends within a tick (the tree state's samples at ~sync_rate can miss it).
uint8 STARTED=0
uint8 SUCCEEDED=1
uint8 FAILED=2
uint8 HALTED=3              # automatic execution stopped at the failed leaf named here
uint8 BEHAVIOR_COMPLETE=4   # automatic execution reached the end; no leaf named
time stamp                  # ROS time (sim time on the simulator) of the tick it happened in
uint8 event
uint32 node_id              # the leaf's id in the tree state (0 for BEHAVIOR_COMPLETE)
int32 index                 # the leaf's execution index (-1 for BEHAVIOR_COMPLETE)
string name
string type                 # the leaf's node type
string reason               # FAILED, HALTED: the leaf's latest warning or error, empty if it logged none
