<!-- Top-level bring-up of the robot stand-in: the Bullet simulator and the whole-body controller.
     roslaunch humanoid_wbc robot.launch world:=table_balls [headless:=true] [camera:=true] [seed:=N]
     The simulator holds physics until the controller's first joint command. -->
<launch>
  <arg name="world" default="door_right_pull"/>
  <arg name="seed" default="0"/>
  <arg name="headless" default="true"/>
  <arg name="camera" default="true"/>
  <arg name="pelvis_support" default="none"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="duration" default="0"/>
  <arg name="overrides" default="" doc="a YAML file of controller parameters loaded after the defaults"/>
  <arg name="controller_required" default="true" doc="false: the launch outlives a dead controller"/>
  <arg name="lockstep" default="true" doc="the simulator waits for each control tick (robust timing on a loaded machine)"/>
  <arg name="preview" default="true" doc="the controller's kinematic preview (executor preview mode, rviz ghost)"/>
  <include file="$(find bullet_sim)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="headless" value="$(arg headless)"/>
    <arg name="camera" value="$(arg camera)"/>
    <arg name="pelvis_support" value="$(arg pelvis_support)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="wait_for_command" value="true"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
  </include>
  <include file="$(dirname)/wbc.launch">
    <arg name="overrides" value="$(arg overrides)"/>
    <arg name="required" value="$(arg controller_required)"/>
    <arg name="preview" value="$(arg preview)"/>
  </include>
</launch>
