# The robot refused a field write from an operator: the write is dropped and the robot's tree is unchanged.
uint64 sender_id
uint64 sequence
uint32 node_id        # 0: a root field
string field
string reason
