<launch>
  <!-- The operator side: rviz with the behavior tree panel, the robot model and the camera cloud.
       It follows an executor that runs elsewhere (robot side); with executor:=true it also starts one
       here, for trying the panel without a robot. Killing this leaves the robot executing. -->
  <arg name="executor" default="false"/>
  <arg name="behavior" default="examples/DoorLike.json"/>
  <arg name="rviz_config" default="$(dirname)/../config/rviz/operator.rviz"/>
  <arg name="robot_description" default="true"/>
  <!-- The first-person overlay (camera image with the scene drawn on it) for rviz's Image display.
       It reads the camera's full image stream: over a thin link, run it on the robot instead. -->
  <arg name="overlay" default="true"/>
  <!-- With executor:=true, record:=true records the run for behavior_cli replay (executor.launch's option). -->
  <arg name="record" default="false"/>
  <arg name="record_dir" default=""/>

  <param if="$(arg robot_description)" name="robot_description" textfile="$(dirname)/../config/robots/humanoid.urdf"/>

  <include if="$(arg executor)" file="$(find behavior_core)/launch/executor.launch">
    <arg name="behavior" value="$(arg behavior)"/>
    <arg name="behaviors_dir" value="$(dirname)/../config/behaviors"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="record_dir" value="$(arg record_dir)"/>
  </include>

  <include if="$(arg overlay)" file="$(find scene_objects_plugins)/launch/scene_overlay.launch"/>

  <node pkg="rviz" type="rviz" name="operator_rviz" args="-d $(arg rviz_config)" required="false" output="screen"/>
</launch>
