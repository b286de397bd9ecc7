# A doorway without a door: two fixed posts 1 m ahead of the robot, 0.91 m apart (a standard door's
# clear width). Walking tests step through it.
name: doorway_posts
robot:
  pose: {x: 0.0, y: 0.0, yaw_deg: 0.0}   # soles' midpoint on the floor; the robot faces +x
objects:
  - {name: left_post, type: box, size: {x: 0.1, y: 0.1, z: 2.0}, mass: 0.0, pose: {x: 1.0, y: 0.505, z: 1.0}}
  - {name: right_post, type: box, size: {x: 0.1, y: 0.1, z: 2.0}, mass: 0.0, pose: {x: 1.0, y: -0.505, z: 1.0}}
