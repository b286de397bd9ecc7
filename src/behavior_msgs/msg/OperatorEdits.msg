# What an operator replica sends the robot: field writes it has not seen applied, and requests for
# full payloads it is missing. Sent when there is something to send, resent until acknowledged.
uint64 sender_id
string operator_id   # who writes: field writes are applied only from the authority lease's holder
uint64 sequence
FieldWrite[] writes
uint32[] full_payload_requests
bool request_all
