# door_right_pull with the robot standing within reach of the lever (manipulation tests and demos).
name: door_right_pull_at_lever
robot:
  pose: {x: -0.65, y: 0.58, yaw_deg: 0.0}  # latch side: the right hand reaches the lever, the panel swings clear
  randomize: {x: 0.03, y: 0.03, yaw_deg: 3.0}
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
