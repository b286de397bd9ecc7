# All detections in one camera image. header.stamp and header.frame_id are those of the image
# the detections were computed from (not the time they were published).
Header header
uint32 image_width
uint32 image_height
Detection[] detections
