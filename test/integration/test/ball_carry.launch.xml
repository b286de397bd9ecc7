<!-- Shared by the ball carry tests: the demo of the ball_beside_robot task (launch/demo.launch:
     simulator with the head camera, whole-body controller, the OpenCV color detector, the executor
     hosting the behavior scene and running carry/CarryBall.json automatically; its ball frame is
     perceived: scene/ball) and the test. Included with arguments. -->
<launch>
  <arg name="test_name" default="ball_carry"/>
  <arg name="seed" default="0" doc="the world's randomization (0: nominal)"/>
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <arg name="knock" default="0.0" doc="m the ball is moved along x as the hand comes over it (0: never)"/>
  <include file="$(dirname)/../../../launch/demo.launch">
    <arg name="task" value="ball_beside_robot"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="progress" value="false"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
  </include>
  <test test-name="$(arg test_name)" pkg="integration_tests" type="ball_carry_test.py" time-limit="300">
    <param name="ball" value="ball_1"/>
    <param name="hand" value="right"/>
    <param name="min_distance" value="2.0"/>
    <!-- the perceived ball frame against the ball's center before the grasp -->
    <param name="frame" value="scene/ball"/>
    <param name="frame_tolerance" value="0.02"/>
    <param name="timeout" value="240.0"/>
    <param name="knock" value="$(arg knock)"/>
    <!-- the fallback's try: the ball's color in the hand, which a knocked ball is not -->
    <rosparam param="tolerated">["Ball in the right hand"]</rosparam>
  </test>
</launch>
