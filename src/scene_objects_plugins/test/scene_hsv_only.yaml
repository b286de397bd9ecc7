# The scene fed by the OpenCV color detector alone (scene_color_balls.test): no semantic stand-in.
detection_topics: [/head_camera/hsv_detections]
