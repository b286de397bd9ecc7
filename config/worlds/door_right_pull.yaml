# Right-hinged door that opens toward the robot, with a spring closer.
name: door_right_pull
robot:
  pose: {x: -2.0, y: 0.0, yaw_deg: 0.0}   # soles' midpoint on the floor, 2 m before the doorway; the robot faces +x
  randomize: {x: 0.5, y: 0.2, yaw_deg: 8.0}   # starts 1.5 - 2.5 m out (the paper's approach)
objects:
  - name: door
    type: door
    pose: {x: 0.0, y: 0.0}                # doorway middle on the floor; +x is the far side
    hinge_side: right                        # as seen by the approaching robot
    opens: pull
    width: 0.91
    closer: {stiffness: 6.0, preload: 3.0, damping: 8.0}
    lever: {stiffness: 0.6, preload: 0.3, release_deg: 35.0, max_deg: 60.0}
    randomize: {width: 0.05, closer.stiffness: 2.0, closer.preload: 1.0}
