# One detected object instance in an image, as a YOLO-style segmentation detector reports it.
string class_name                  # e.g. door_lever, door_knob, push_bar, door_panel, sports_ball, bottle, cup, container, table, person
float32 confidence                 # 0..1
sensor_msgs/RegionOfInterest box   # pixel box in the image named by DetectionArray.header
sensor_msgs/Image mask             # mono8, box.width x box.height, 255 where the instance is, 0 elsewhere
