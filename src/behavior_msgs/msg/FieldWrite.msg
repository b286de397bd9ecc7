# One CRDT write of a bidirectional field. node_id 0 addresses a root field.
uint32 node_id
string field
string value_json
ModificationRecord record
