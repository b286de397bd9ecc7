# The full payload of one node: sent when its definition changed, when a peer asked for it, or when its
# status is fresh. Field values come from the node type's field declaration; there is no per-type message.
uint32 id
uint32 definition_id        # nodes that show one shared definition (a file referenced twice) share it
string type
string file_path            # non-empty for the root of a file, relative to the behaviors root
string definition_json      # {"field": value, ...}: every declared field and the fields the type does not know
uint32 definition_revision
ModificationRecord[] field_records   # one per declared field, in declaration order
ModificationRecord children_record
string cannot_execute_reason
NodeLogEntry[] log
