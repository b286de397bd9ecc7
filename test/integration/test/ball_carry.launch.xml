<!-- Shared by the ball carry tests: simulator (head camera on) + whole-body controller, the OpenCV
     color detector, the executor hosting the behavior scene and running carry/CarryBall.json
     automatically (its ball frame is perceived: scene/ball), and the test. Included with arguments. -->
<launch>
  <arg name="test_name" default="ball_carry"/>
  <arg name="seed" default="0" doc="the world's randomization (0: nominal)"/>
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <include file="$(find humanoid_wbc)/launch/robot.launch">
    <arg name="world" value="ball_beside_robot"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="camera" value="true"/>
    <arg name="headless" value="true"/>
  </include>
  <include file="$(find scene_objects_plugins)/launch/hsv_ball_detector.launch"/>
  <include file="$(find behavior_core)/launch/executor.launch">
    <arg name="behavior" value="carry/CarryBall.json"/>
    <arg name="behaviors_dir" value="$(arg config_dir)/behaviors"/>
    <arg name="auto" value="true"/>
    <arg name="scene_plugin" value="scene_objects_plugins/RosScene"/>
  </include>
  <test test-name="$(arg test_name)" pkg="integration_tests" type="ball_carry_test.py" time-limit="300">
    <param name="ball" value="ball_1"/>
    <param name="hand" value="right"/>
    <param name="min_distance" value="2.0"/>
    <!-- the perceived ball frame against the ball's center before the grasp -->
    <param name="frame" value="scene/ball"/>
    <param name="frame_tolerance" value="0.02"/>
    <param name="timeout" value="240.0"/>
  </test>
</launch>
