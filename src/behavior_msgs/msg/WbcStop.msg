# Stop commands of the whole-body controller (topic /wbc/stop): each named command is aborted and
# its part holds where it is now (a walk finishes the step in the air and stands). Empty = stop all.
string[] command_ids
