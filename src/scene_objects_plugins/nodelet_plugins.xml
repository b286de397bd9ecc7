<library path="lib/libscene_objects_nodelets">
  <class name="scene_objects_plugins/HsvBallDetector" type="scene_objects_plugins::HsvBallDetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>The OpenCV color-ball detector (the hsv_ball_detector node's topics and ~parameters) in a nodelet manager.</description>
  </class>
</library>
