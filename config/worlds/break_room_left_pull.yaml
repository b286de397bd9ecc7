# Break-room door: left-hinged pull door with a stiff lever and no closer; it stays where left.
name: break_room_left_pull
robot:
  pose: {x: -1.3, y: 0.0, yaw_deg: 0.0}
  randomize: {x: 0.1, y: 0.1, yaw_deg: 5.0}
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
