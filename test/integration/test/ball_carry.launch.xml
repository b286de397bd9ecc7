<!-- Shared by the ball carry tests: simulator + whole-body controller, the test-only ball frame,
     the executor running carry/CarryBall.json automatically, and the test. Included with arguments. -->
<launch>
  <arg name="test_name" default="ball_carry"/>
  <arg name="seed" default="0" doc="the world's randomization (0: nominal)"/>
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <include file="$(find humanoid_wbc)/launch/robot.launch">
    <arg name="world" value="ball_beside_robot"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="camera" value="false"/>
    <arg name="headless" value="true"/>
  </include>
  <node name="object_frames" pkg="integration_tests" type="object_frame_publisher.py">
    <rosparam param="objects">[ball_1]</rosparam>
  </node>
  <include file="$(find behavior_core)/launch/executor.launch">
    <arg name="behavior" value="carry/CarryBall.json"/>
    <arg name="behaviors_dir" value="$(arg config_dir)/behaviors"/>
    <arg name="auto" value="true"/>
  </include>
  <test test-name="$(arg test_name)" pkg="integration_tests" type="ball_carry_test.py" time-limit="300">
    <param name="ball" value="ball_1"/>
    <param name="hand" value="right"/>
    <param name="min_distance" value="2.0"/>
    <param name="timeout" value="240.0"/>
  </test>
</launch>
