# A bottle on a table in front of a right pull door: pick the bottle, then go through the door.
name: table_bottle_door
robot:
  pose: {x: -2.5, y: 0.0, yaw_deg: 0.0}
  randomize: {x: 0.1, y: 0.1, yaw_deg: 5.0}
objects:
  - name: table
    type: table
    pose: {x: -1.6, y: -0.9, yaw_deg: 90.0}
    length: 0.8
    width: 0.6
    height: 0.75
    randomize: {x: 0.05, y: 0.05, yaw_deg: 5.0, height: 0.03}
  - {name: bottle, type: bottle, pose: {x: -1.65, y: -0.9, z: 0.79}, randomize: {x: 0.05, y: 0.1}}
  - name: door
    type: door
    pose: {x: 0.0, y: 0.0}
    hinge_side: right
    opens: pull
    width: 0.91
    closer: {stiffness: 6.0, preload: 3.0, damping: 8.0}
    lever: {stiffness: 0.6, preload: 0.3, release_deg: 35.0, max_deg: 60.0}
    randomize: {width: 0.05, closer.stiffness: 2.0, closer.preload: 1.0}
