<!-- One demo for any task: the simulator and the whole-body controller (the robot stand-in), the
     behavior scene and the executor on the robot side, the task's behavior in automatic execution,
     and a progress printer (one line per leaf as it starts and ends, a summary at the end).

       roslaunch launch/demo.launch task:=door_right_pull [seed:=N] [rviz:=true] [auto:=false]

     Tasks are world names (config/worlds). The door worlds run door/DoorTraversal.json: the door is
     perceived, its kind routes to the matching door behavior. ball_beside_robot runs
     carry/CarryBall.json with the OpenCV ball detector. behavior:= runs another file on the task's
     world. exit_when_done:=true ends the launch after the summary (the headless demo of ./run.sh). -->
<launch>
  <arg name="task" default="door_right_pull"/>
  <arg name="seed" default="0" doc="the world's randomization: start pose and door or table parameters (0: nominal)"/>
  <arg name="rviz" default="false" doc="the operator view: rviz with the behavior panel, the camera and the ghost"/>
  <arg name="auto" default="true" doc="start the behavior in automatic execution"/>
  <arg name="behavior" default="" doc="a behavior file under config/behaviors (empty: the task's)"/>
  <arg name="progress" default="true"/>
  <arg name="exit_when_done" default="false"/>
  <arg name="wbc_overrides" default="" doc="a YAML file of controller parameters loaded after the defaults"/>
  <arg name="record" default="false" doc="record the run for behavior_cli replay"/>
  <arg name="record_dir" default=""/>
  <arg name="config_dir" default="$(dirname)/../config"/>
  <arg name="nodelets" default="true" doc="simulator, controller and ball detector as nodelets in one robot process"/>

  <!-- The one table of which behavior runs each task. An unknown task stops the launch before
       anything starts, with "no behavior runs task X (tasks: ...; or give behavior:=FILE)". -->
  <arg name="task_behavior" value="$(eval behavior or (lambda table, t: table[t] if t in table else table[
       'no behavior runs task ' + t + ' (tasks: ' + ', '.join(sorted(table)) + '; or give behavior:=FILE)'])({
       'door_right_pull': 'door/DoorTraversal.json', 'door_left_pull': 'door/DoorTraversal.json',
       'door_right_push': 'door/DoorTraversal.json', 'door_left_push': 'door/DoorTraversal.json',
       'break_room_left_pull': 'door/DoorTraversal.json', 'ball_beside_robot': 'carry/CarryBall.json'}, task))"/>
  <arg name="balls" value="$(eval task in ('ball_beside_robot', 'table_balls', 'two_tables'))"/>
  <arg name="kind" value="$(eval 'carry' if balls else 'door')" doc="which phases of config/tasks/phases.yaml time it"/>

  <include file="$(find humanoid_wbc)/launch/robot.launch">
    <arg name="world" value="$(arg task)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="camera" value="true"/>
    <arg name="headless" value="true"/>
    <arg name="overrides" value="$(arg wbc_overrides)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
  </include>
  <include if="$(arg balls)" file="$(find scene_objects_plugins)/launch/hsv_ball_detector.launch">
    <arg name="manager" value="$(eval 'robot_manager' if nodelets else '')"/>
  </include>
  <include file="$(find behavior_core)/launch/executor.launch">
    <arg name="behavior" value="$(arg task_behavior)"/>
    <arg name="behaviors_dir" value="$(arg config_dir)/behaviors"/>
    <arg name="auto" value="$(arg auto)"/>
    <arg name="scene_plugin" value="scene_objects_plugins/RosScene"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="record_dir" value="$(arg record_dir)"/>
  </include>
  <node if="$(arg progress)" pkg="behavior_core" type="behavior_progress" name="behavior_progress"
        output="screen" required="$(arg exit_when_done)">
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <rosparam command="load" file="$(arg config_dir)/tasks/phases.yaml" ns="phase_table"/>
    <param name="phase_kind" value="$(arg kind)"/>
  </node>
  <include if="$(arg rviz)" file="$(dirname)/operator.launch">
    <arg name="robot_description" value="false"/>
  </include>
</launch>
