<!-- Top-level bring-up of the robot stand-in: the Bullet simulator and the whole-body controller.
     roslaunch humanoid_wbc robot.launch world:=table_balls [headless:=true] [camera:=true] [seed:=N] [nodelets:=false]
     The simulator holds physics until the controller's first joint command. By default both run as
     nodelets in one manager (robot_manager): the lockstep's joint states and commands pass by pointer.
     nodelets:=false runs them as two processes (a split across machines, a controller killed alone). -->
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
  <arg name="nodelets" default="true" doc="simulator and controller as nodelets in one manager process"/>
  <arg name="manager" value="$(eval 'robot_manager' if nodelets else '')"/>
  <node if="$(arg nodelets)" name="robot_manager" pkg="nodelet" type="nodelet" args="manager" output="screen"
        required="true"/>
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
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include file="$(dirname)/wbc.launch">
    <arg name="overrides" value="$(arg overrides)"/>
    <arg name="required" value="$(arg controller_required)"/>
    <arg name="preview" value="$(arg preview)"/>
    <arg name="manager" value="$(arg manager)"/>
  </include>
</launch>
