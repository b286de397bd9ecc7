# Every touching pair of bodies after one physics step (/sim/ground_truth/contacts).
std_msgs/Header header
SimContact[] contacts
