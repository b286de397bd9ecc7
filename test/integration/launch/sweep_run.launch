<!-- One run of door_sweep (rosrun integration_tests door_sweep): the demo (launch/demo.launch:
     simulator + whole-body controller, the behavior scene, the executor running the behavior
     automatically) on a world with a seed, and sweep_monitor.py, which writes the outcome to
     result_file and ends the launch. The behaviors run on perceived frames. task: door or carry
     (how the run is scored; the demo adds the OpenCV ball detector on the ball worlds). -->
<launch>
  <arg name="world"/>
  <arg name="behavior" default="" doc="empty: the one the demo runs for the world"/>
  <arg name="seed" default="0"/>
  <arg name="task" default="door"/>
  <arg name="ball" default="ball_1"/>
  <arg name="hand" default="right"/>
  <arg name="result_file"/>
  <arg name="progress_file" default=""/>
  <arg name="balance_log" default=""/>
  <arg name="joint_log" default=""/>
  <arg name="timeout" default="240.0"/>
  <arg name="min_open_deg" default="30.0"/>
  <arg name="settle" default="3.0"/>
  <arg name="push_newtons" default="0.0"/>
  <arg name="push_duration" default="0.2"/>
  <arg name="push_leaf" default="Pull door open"/>
  <arg name="push_delay" default="1.0"/>
  <arg name="push_direction" default="[-1.0, 0.0, 0.0]"/>
  <arg name="knock" default="0.0" doc="m the ball is moved along x when knock_leaf starts (0: never)"/>
  <arg name="knock_leaf" default="Right hand over ball"/>
  <arg name="wbc_overrides" default=""/>
  <!-- record:=true records the run for behavior_cli replay (executor.launch's record option). -->
  <arg name="record" default="false"/>
  <arg name="record_dir" default=""/>
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <include file="$(dirname)/../../../launch/demo.launch">
    <arg name="task" value="$(arg world)"/>
    <arg name="behavior" value="$(arg behavior)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="progress" value="false"/>
    <!-- sweep_monitor turns automatic execution on once it hears the executor: no leaf goes unseen. -->
    <arg name="auto" value="false"/>
    <arg name="wbc_overrides" value="$(arg wbc_overrides)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="record_dir" value="$(arg record_dir)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
  </include>
  <node name="sweep_monitor" pkg="integration_tests" type="sweep_monitor.py" required="true" output="screen">
    <param name="task" value="$(arg task)"/>
    <param name="start_behavior" value="true"/>
    <param name="ball" value="$(arg ball)"/>
    <param name="hand" value="$(arg hand)"/>
    <param name="result_file" value="$(arg result_file)"/>
    <param name="progress_file" value="$(arg progress_file)"/>
    <param name="balance_log" value="$(arg balance_log)"/>
    <param name="joint_log" value="$(arg joint_log)"/>
    <param name="timeout" value="$(arg timeout)"/>
    <param name="min_open_deg" value="$(arg min_open_deg)"/>
    <param name="settle" value="$(arg settle)"/>
    <param name="push_newtons" value="$(arg push_newtons)"/>
    <param name="push_duration" value="$(arg push_duration)"/>
    <param name="push_leaf" value="$(arg push_leaf)"/>
    <param name="push_delay" value="$(arg push_delay)"/>
    <rosparam param="push_direction" subst_value="true">$(arg push_direction)</rosparam>
    <param name="knock" value="$(arg knock)"/>
    <param name="knock_leaf" value="$(arg knock_leaf)"/>
  </node>
</launch>
