# One entry of a behavior node's ring of recent log messages.
uint8 DEBUG=0
uint8 INFO=1
uint8 WARN=2
uint8 ERROR=3
time stamp
uint8 level
string text
