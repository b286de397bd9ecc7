<!-- Shared by the DoorFrame tests: the robot 1.3 m before a closed door looks at it and sets up
     scene/door and scene/door_frame (LookAtDoorFrame.json); the test compares the doorway frame,
     push or pull and the hinge side with the simulator's door (ground truth, read only by the test). -->
<launch>
  <arg name="world"/>
  <arg name="opens"/>
  <arg name="hinge_side"/>
  <arg name="test_name"/>
  <arg name="seed" default="0"/>
  <include file="$(find humanoid_wbc)/launch/robot.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="camera" value="true"/>
    <arg name="headless" value="true"/>
  </include>
  <include file="$(find behavior_core)/launch/executor.launch">
    <arg name="behavior" value="LookAtDoorFrame.json"/>
    <arg name="behaviors_dir" value="$(dirname)/behaviors"/>
    <arg name="auto" value="true"/>
    <arg name="scene_plugin" value="scene_objects_plugins/RosScene"/>
  </include>
  <test test-name="$(arg test_name)" pkg="integration_tests" type="door_frame_test.py" time-limit="200">
    <param name="opens" value="$(arg opens)"/>
    <param name="hinge_side" value="$(arg hinge_side)"/>
    <param name="position_tolerance" value="0.03"/>
    <param name="yaw_tolerance_deg" value="3.0"/>
    <param name="samples" value="10"/>
  </test>
</launch>
