<launch>
  <!-- The robot-side behavior executor. behavior: a file relative to behaviors_dir. -->
  <arg name="behavior" default=""/>
  <arg name="behaviors_dir" default="$(find behavior_core)/../../config/behaviors"/>
  <arg name="auto" default="false"/>
  <arg name="tick_rate" default="60.0"/>
  <arg name="sync_rate" default="30.0"/>
  <arg name="node_name" default="behavior_executor"/>
  <!-- Joint sign table: ~mirror_node and the action nodes' right-side joint presets. -->
  <arg name="mirror_table" default="$(find behavior_core)/../../config/robots/humanoid_mirror.yaml"/>
  <!-- The behavior scene: a behavior_core::SceneProvider plugin by name, e.g.
       scene_objects_plugins/RosScene; empty runs no perception. Its parameters: scene_config. -->
  <arg name="scene_plugin" default=""/>
  <arg name="scene_config" default="$(find behavior_core)/../../config/scene/scene.yaml"/>
  <!-- Who may edit: the authority lease's duration and the allowlist of operator ids. -->
  <arg name="authority_config" default="$(find behavior_core)/../../config/operators.yaml"/>
  <!-- Every accepted edit and automatic run, one JSON line each; empty: $ROS_HOME/behavior_edit_log.jsonl. -->
  <arg name="edit_log_file" default=""/>
  <!-- A frame whose newest transform is older than this (s of ROS time) is stale: actions refuse it,
       and a running action whose frame goes stale stops. -->
  <arg name="max_frame_age" default="1.0"/>
  <!-- Preview mode: actions command the kinematic preview (humanoid_wbc wbc.launch preview:=true)
       on this controller namespace, and robot frames resolve to its ghost's under this prefix. -->
  <arg name="preview_controller_namespace" default="/preview/wbc"/>
  <arg name="preview_frame_prefix" default="preview/"/>
  <!-- record:=true records the run for `behavior_cli replay` (behavior_recorder): tree state, edits, scene,
       controller commands, tf, joint states and the camera at record_camera_rate, one bag named with its
       start time under record_dir (empty: $ROS_HOME/behavior_recordings). -->
  <arg name="record" default="false"/>
  <arg name="record_dir" default=""/>
  <arg name="record_camera" default="/head_camera/color/image_raw"/>
  <arg name="record_camera_rate" default="2.0"/>
  <arg name="record_camera_scale" default="2"/>
  <node pkg="behavior_core" type="behavior_executor" name="$(arg node_name)" output="screen" required="false">
    <param name="behavior" value="$(arg behavior)"/>
    <param name="behaviors_dir" value="$(arg behaviors_dir)"/>
    <param name="auto" value="$(arg auto)"/>
    <param name="tick_rate" value="$(arg tick_rate)"/>
    <param name="sync_rate" value="$(arg sync_rate)"/>
    <param name="mirror_table_file" value="$(arg mirror_table)"/>
    <param name="scene_plugin" value="$(arg scene_plugin)"/>
    <param name="edit_log_file" value="$(arg edit_log_file)"/>
    <param name="max_frame_age" value="$(arg max_frame_age)"/>
    <param name="preview_controller_namespace" value="$(arg preview_controller_namespace)"/>
    <param name="preview_frame_prefix" value="$(arg preview_frame_prefix)"/>
    <rosparam if="$(eval scene_plugin != '')" command="load" ns="scene" file="$(arg scene_config)"/>
    <rosparam command="load" ns="authority" file="$(arg authority_config)"/>
  </node>
  <node if="$(arg record)" pkg="behavior_core" type="behavior_recorder" name="$(arg node_name)_recorder"
        output="screen" required="false">
    <param name="executor" value="$(arg node_name)"/>
    <param name="directory" value="$(arg record_dir)"/>
    <param name="camera" value="$(arg record_camera)"/>
    <param name="camera_rate" value="$(arg record_camera_rate)"/>
    <param name="camera_scale" value="$(arg record_camera_scale)"/>
  </node>
</launch>
