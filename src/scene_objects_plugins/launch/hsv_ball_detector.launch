<launch>
  <!-- The OpenCV color-ball detector on a camera: detections of class <class_prefix>/<color> on
       <camera>/hsv_detections, for the scene's detection_topics. -->
  <arg name="camera" default="/head_camera"/>
  <arg name="config" default="$(find behavior_core)/../../config/scene/hsv_ball_detector.yaml"/>
  <node pkg="scene_objects_plugins" type="hsv_ball_detector" name="hsv_ball_detector" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <remap from="image" to="$(arg camera)/color/image_raw"/>
    <remap from="detections" to="$(arg camera)/hsv_detections"/>
  </node>
</launch>
