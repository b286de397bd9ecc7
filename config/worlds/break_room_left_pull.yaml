# Break-room door: left-hinged pull door with a stiff lever and no closer; it stays where left.
name: break_room_left_pull
robot:
  pose: {x: -2.0, y: 0.0, yaw_deg: 0.0}   # soles' midpoint on the floor, 2 m before the doorway; the robot faces +x
  randomize: {x: 0.5, y: 0.2, yaw_deg: 8.0}   # starts 1.5 - 2.5 m out (the paper's approach)
objects:
  - name: door
    type: door
    pose: {x: 0.0, y: 0.0}
    hinge_side: left
    opens: pull
    width: 0.86
    closer: {stiffness: 0.0, preload: 0.0, damping: 0.5}
    hinge_friction: 1.0
    lever: {stiffness: 1.5, preload: 0.8, release_deg: 40.0, max_deg: 55.0}
    randomize: {width: 0.04, hinge_friction: 0.3}
