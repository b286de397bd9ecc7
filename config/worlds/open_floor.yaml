# Open floor, nothing on it: walking tests and demos that need room (4 m in every direction).
name: open_floor
robot:
  pose: {x: 0.0, y: 0.0, yaw_deg: 0.0}   # soles' midpoint on the floor; the robot faces +x
objects: []
