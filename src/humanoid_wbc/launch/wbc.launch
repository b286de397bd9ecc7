<!-- The whole-body controller (needs /robot_description and the robot's /joint_states, tf).
     overrides: an optional YAML file loaded after the defaults (tests, tuning). -->
<launch>
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <arg name="overrides" default=""/>
  <!-- false: the launch outlives the controller (fault-injection tests kill and restart it). -->
  <arg name="required" default="true"/>
  <!-- The kinematic preview: the same controller on a kinematic robot under /preview (its ghost's
       frames preview/<link>, its description /preview/robot_description for rviz). The executor's
       preview mode sends actions there instead of to the robot. -->
  <arg name="preview" default="true"/>
  <!-- A nodelet manager to load the controller into (humanoid_wbc/Wbc, beside the simulator's);
       empty: the wbc executable, its own process. -->
  <arg name="manager" default=""/>
  <node name="wbc" pkg="$(eval 'nodelet' if manager else 'humanoid_wbc')" type="$(eval 'nodelet' if manager else 'wbc')"
        args="$(eval 'load humanoid_wbc/Wbc ' + manager if manager else '')" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(arg config_dir)/robots/humanoid_wbc.yaml"/>
    <rosparam command="load" file="$(arg config_dir)/robots/humanoid_walking.yaml"/>
    <rosparam if="$(eval overrides != '')" command="load" file="$(arg overrides)"/>
  </node>
  <group if="$(arg preview)" ns="preview">
    <param name="robot_description" textfile="$(arg config_dir)/robots/humanoid.urdf"/>
    <node name="wbc" pkg="humanoid_wbc" type="wbc_preview" output="screen">
      <rosparam command="load" file="$(arg config_dir)/robots/humanoid_wbc.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/robots/humanoid_walking.yaml"/>
      <rosparam if="$(eval overrides != '')" command="load" file="$(arg overrides)"/>
    </node>
  </group>
</launch>
