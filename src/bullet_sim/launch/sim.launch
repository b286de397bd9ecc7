<!-- The Bullet simulator standing in for the robot.
     roslaunch bullet_sim sim.launch world:=door_right_pull [seed:=N] [headless:=true]
     world: a file name in config/worlds/ (without .yaml). seed 0 = the nominal world. -->
<launch>
  <arg name="world" default="door_right_pull"/>
  <arg name="seed" default="0"/>
  <arg name="headless" default="true"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="pelvis_support" default="none"/>
  <arg name="camera" default="true"/>
  <arg name="duration" default="0" doc="stop after this much simulated time (s); 0 = run until shut down"/>
  <arg name="joint_hold" default="false" doc="start the stand-in joint-hold controller"/>
  <arg name="wait_for_command" default="$(arg joint_hold)" doc="start physics at the first joint command"/>
  <arg name="lockstep" default="false" doc="after each joint state, wait (at most 0.1 s wall) for the controller's command stamped with it"/>
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <arg name="robot_file" default="$(arg config_dir)/robots/humanoid.yaml"/>
  <arg name="manager" default="" doc="a nodelet manager to load the simulator into (bullet_sim/Sim); empty: the sim executable"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(arg config_dir)/robots/humanoid.urdf"/>

  <node name="sim" pkg="$(eval 'nodelet' if manager else 'bullet_sim')" type="$(eval 'nodelet' if manager else 'sim')"
        args="$(eval 'load bullet_sim/Sim ' + manager if manager else '')" output="screen" required="true">
    <param name="world_file" value="$(arg config_dir)/worlds/$(arg world).yaml"/>
    <param name="robot_file" value="$(arg robot_file)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="pelvis_support" value="$(arg pelvis_support)"/>
    <param name="camera/enabled" value="$(arg camera)"/>
    <param name="wait_for_command" value="$(arg wait_for_command)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="duration" value="$(arg duration)"/>
  </node>

  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher">
    <param name="publish_frequency" value="100.0"/>
  </node>

  <node if="$(arg joint_hold)" name="joint_hold" pkg="bullet_sim" type="joint_hold">
    <param name="robot_file" value="$(arg robot_file)"/>
  </node>

  <node unless="$(arg headless)" name="rviz" pkg="rviz" type="rviz" args="-d $(dirname)/sim.rviz"/>
</launch>
