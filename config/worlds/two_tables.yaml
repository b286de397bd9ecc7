# Tables A and B several meters apart; a ball on A to carry to B.
name: two_tables
robot:
  pose: {x: 0.0, y: 0.0, yaw_deg: 0.0}
  randomize: {x: 0.1, y: 0.1, yaw_deg: 5.0}
objects:
  - name: table_a
    type: table
    pose: {x: 0.85, y: 0.0, yaw_deg: 90.0}
    height: 0.75
    randomize: {x: 0.05, y: 0.1, yaw_deg: 5.0, height: 0.04}
  - name: table_b
    type: table
    pose: {x: 0.5, y: 3.5, yaw_deg: 0.0}
    height: 0.75
    randomize: {x: 0.2, y: 0.2, yaw_deg: 10.0, height: 0.04}
  - {name: ball_1, type: ball, color: yellow, pose: {x: 0.8, y: 0.0, z: 0.84}, randomize: {x: 0.04, y: 0.08}}
