# A ball on a small table at the robot's right hand, and open floor ahead: pick it up and carry it.
name: ball_beside_robot
robot:
  pose: {x: 0.0, y: 0.0, yaw_deg: 0.0}    # soles' midpoint on the floor; the robot faces +x
  randomize: {x: 0.02, y: 0.02, yaw_deg: 2.0}
objects:
  - name: side_table
    type: table
    pose: {x: 0.15, y: -0.58, yaw_deg: 0.0}  # 0.4 x 0.4 m top, its near edge 0.38 m right of the robot
    length: 0.4
    width: 0.4
    height: 0.8
  # Starts just above the top and drops onto it, 5 cm in from the near edge.
  - {name: ball_1, type: ball, color: yellow, pose: {x: 0.15, y: -0.43, z: 0.85}, randomize: {x: 0.02, y: 0.01}}
