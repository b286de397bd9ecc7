# The robot's tree, published at ~sync_rate. Every node appears once, depth-first, as a compact entry in
# the parallel arrays below (about 11 bytes a node); full payloads ride along where needed.
uint64 sender_id
uint64 instance_id          # changes when the executor restarts, so replicas resynchronize
uint64 sequence
time stamp

# Root fields written by robot and operators, each with its own record.
bool automatic_execution
int32 next_execution_index
bool manual_step_requested
bool concurrency_enabled
bool preview_mode
bool reset_failures_requested
ModificationRecord[] root_field_records   # in the order above

uint32 root_id              # 0: no tree loaded
uint32 next_free_id
uint32 next_node_id         # the leaf at the next execution index, 0 at the end
ModificationRecord topology_record        # bumped by every structural change
string behavior_file        # the loaded file, relative to the behaviors root

# Compact, depth-first.
uint32[] ids
uint16[] child_counts
uint32[] definition_ids          # nodes showing one shared definition have the same id
uint16[] definition_revisions    # low 16 bits of NodePayload.definition_revision: a change shows
uint8 STATUS_ACTIVE=1
uint8 STATUS_NEXT=2
uint8 STATUS_CAN_EXECUTE=4
uint8 STATUS_EXECUTING=8
uint8 STATUS_FAILED=16
uint8[] status_bits

NodePayload[] full_payloads

# The last OperatorEdits sequence the robot applied from each operator.
uint64[] acked_senders
uint64[] acked_sequences
