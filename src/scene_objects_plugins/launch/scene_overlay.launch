<launch>
  <!-- The operator's first-person view (scene_overlay): the camera's image with the detections'
       masks, the persistent detections, the scene objects' frames and the goal of the action selected
       in a behavior panel (its Selected Goal Topic) drawn on it, published on
       <camera>/overlay (sensor_msgs/Image, bgr8) for rviz's Image display (config/rviz/operator.rviz).
       It reads the scene's own configuration (detection_topics, world_frame): one list of detectors. -->
  <arg name="camera" default="/head_camera"/>
  <arg name="executor" default="/behavior_executor"/>
  <arg name="scene_config" default="$(find behavior_core)/../../config/scene/scene.yaml"/>
  <arg name="selected_goal_topic" default="/behavior_selected_goal"/>
  <node pkg="scene_objects_plugins" type="scene_overlay" name="scene_overlay" output="screen">
    <rosparam command="load" file="$(arg scene_config)"/>
    <param name="image_topic" value="$(arg camera)/color/image_raw"/>
    <param name="camera_info_topic" value="$(arg camera)/color/camera_info"/>
    <param name="scene_state_topic" value="$(arg executor)/scene/state"/>
    <param name="selected_goal_topic" value="$(arg selected_goal_topic)"/>
    <remap from="overlay" to="$(arg camera)/overlay"/>
  </node>
</launch>
