# One privileged scene object (what behaviors reference by name) as the scene holds it.
string name
string type          # its scene object type (DetectedObject, Door, ApproachTable, ...)
string frame_id      # scene/<name> on tf2 (parts scene/<name>/<part>)
bool frozen          # its frames no longer follow perception
bool ready           # a behavior may use its frames now
string reason        # why it is not ready ("" when ready)
string summary       # what perception found beyond the frames ("push door, hinge on the right, closed (2 deg)")
float64 age          # s since the perception its frames come from (-1: no frame yet)
