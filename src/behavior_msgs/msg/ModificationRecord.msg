# The last modification of a bidirectional value (a CRDT last-writer-wins register).
# A higher number wins; equal numbers are won by the later stamp, mapped into the receiver's clock.
uint64 writer_id
uint32 number
time stamp
