<!-- The whole-body controller (needs /robot_description and the robot's /joint_states, tf).
     overrides: an optional YAML file loaded after the defaults (tests, tuning). -->
<launch>
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <arg name="overrides" default=""/>
  <!-- false: the launch outlives the controller (fault-injection tests kill and restart it). -->
  <arg name="required" default="true"/>
  <node name="wbc" pkg="humanoid_wbc" type="wbc" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(arg config_dir)/robots/humanoid_wbc.yaml"/>
    <rosparam command="load" file="$(arg config_dir)/robots/humanoid_walking.yaml"/>
    <rosparam if="$(eval overrides != '')" command="load" file="$(arg overrides)"/>
  </node>
</launch>
