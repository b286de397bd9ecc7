# Simulator ground truth: two bodies touching, summed over their contact points. For tests,
# scoring and diagnostics only. Body names: "robot/<link>", "<object>", "<door>/panel",
# "<door>/lever", "<door>/frame" (posts, header, wall), "floor"; body_a < body_b.
string body_a
string body_b
geometry_msgs/Point position   # world frame, weighted by each point's force
float64 normal_force           # N, summed over the points
uint32 points
