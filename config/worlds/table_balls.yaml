# One table with a yellow and a blue bin and a mix of yellow and blue balls to sort.
name: table_balls
robot:
  pose: {x: 0.0, y: 0.0, yaw_deg: 0.0}
  randomize: {x: 0.1, y: 0.1, yaw_deg: 5.0}
objects:
  - name: table
    type: table
    pose: {x: 0.85, y: 0.0, yaw_deg: 90.0}   # long side (1.2 m) faces the robot
    height: 0.75
    randomize: {x: 0.03, y: 0.05, yaw_deg: 3.0, height: 0.04}
  - {name: bin_yellow, type: bin, color: yellow, pose: {x: 0.85, y: 0.4, z: 0.8, yaw_deg: 90.0}}
  - {name: bin_blue, type: bin, color: blue, pose: {x: 0.85, y: -0.4, z: 0.8, yaw_deg: 90.0}}
  # Balls start just above the highest table top and drop onto it.
  - {name: ball_1, type: ball, color: yellow, pose: {x: 0.75, y: 0.12, z: 0.84}, randomize: {x: 0.04, y: 0.04}}
  - {name: ball_2, type: ball, color: blue, pose: {x: 0.75, y: 0.0, z: 0.84}, randomize: {x: 0.04, y: 0.04}}
  - {name: ball_3, type: ball, color: yellow, pose: {x: 0.75, y: -0.12, z: 0.84}, randomize: {x: 0.04, y: 0.04}}
  - {name: ball_4, type: ball, color: blue, pose: {x: 0.95, y: 0.12, z: 0.84}, randomize: {x: 0.04, y: 0.04}}
  - {name: ball_5, type: ball, color: yellow, pose: {x: 0.95, y: 0.0, z: 0.84}, randomize: {x: 0.04, y: 0.04}}
  - {name: ball_6, type: ball, color: blue, pose: {x: 0.95, y: -0.12, z: 0.84}, randomize: {x: 0.04, y: 0.04}}
