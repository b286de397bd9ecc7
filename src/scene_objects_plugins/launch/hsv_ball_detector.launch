<launch>
  <!-- The OpenCV color-ball detector on a camera: detections of class <class_prefix>/<color> on
       <camera>/hsv_detections, for the scene's detection_topics. -->
  <arg name="camera" default="/head_camera"/>
  <arg name="config" default="$(find behavior_core)/../../config/scene/hsv_ball_detector.yaml"/>
  <!-- A nodelet manager to load it into (robot.launch's robot_manager: images by pointer); empty: its own process. -->
  <arg name="manager" default=""/>
  <node pkg="$(eval 'nodelet' if manager else 'scene_objects_plugins')" type="$(eval 'nodelet' if manager else 'hsv_ball_detector')"
        args="$(eval 'load scene_objects_plugins/HsvBallDetector ' + manager if manager else '')"
        name="hsv_ball_detector" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <remap from="image" to="$(arg camera)/color/image_raw"/>
    <remap from="detections" to="$(arg camera)/hsv_detections"/>
  </node>
</launch>
