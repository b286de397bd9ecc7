<!-- Shared by the door tests: the demo's bring-up (launch/demo.launch: simulator with the head
     camera, whole-body controller, the executor hosting the behavior scene and running the behavior
     automatically; its door frame is perceived: scene/door) and the test. Included with arguments. -->
<launch>
  <arg name="world"/>
  <arg name="behavior"/>
  <arg name="mirror_of" default=""/>
  <arg name="test_name"/>
  <arg name="seed" default="0" doc="the world's randomization (0: nominal)"/>
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <!-- false: the test starts the behavior itself (after its edits). -->
  <arg name="auto" default="true"/>
  <arg name="test_type" default="door_opening_test.py"/>
  <include file="$(dirname)/../../../launch/demo.launch">
    <arg name="task" value="$(arg world)"/>
    <arg name="behavior" value="$(arg behavior)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="auto" value="$(arg auto)"/>
    <arg name="progress" value="false"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
  </include>
  <test test-name="$(arg test_name)" pkg="integration_tests" type="$(arg test_type)" time-limit="300">
    <param name="door" value="door"/>
    <param name="min_open_deg" value="30.0"/>
    <param name="timeout" value="240.0"/>
    <param name="behaviors_dir" value="$(arg config_dir)/behaviors"/>
    <param name="behavior" value="$(arg behavior)"/>
    <param name="mirror_of" value="$(arg mirror_of)"/>
  </test>
</launch>
