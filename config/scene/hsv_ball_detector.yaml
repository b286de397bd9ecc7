# The OpenCV color-ball detector (scene_objects_plugins/hsv_ball_detector), private parameters.
# Ranges on OpenCV's HSV scale (hue 0..179 = degrees / 2); a hue range with min > max wraps through 0.
# Tuned to bullet_sim's named colors, whose shading scales the value only (0.45 of it at least).
class_prefix: sports_ball     # detections are "<class_prefix>/<color>", e.g. sports_ball/yellow
min_area_px: 12               # a 6.6 cm ball 2.5 m away covers about 30 px at 320x180
max_area_px: 20000
min_circle_fill: 0.65         # area / enclosing circle's: a pixelated disc 0.66 (2 px radius) to 0.93; a rectangle 0.35
min_box_fill: 0.6             # area / bounding box's: a disc 0.72-0.8, a turned square 0.5
max_box_fill: 0.88            # an upright square or rectangle fills its box
max_aspect: 1.4               # bounding box, long over short side: a half-hidden ball's is about 2
opening_px: 1                 # speckle removal (morphological opening radius)
colors:
  - {color: yellow, hue: [20, 32], saturation: [120, 255], value: [60, 255]}
  - {color: orange, hue: [9, 18], saturation: [120, 255], value: [60, 255]}
  - {color: red, hue: [172, 5], saturation: [120, 255], value: [60, 255]}
  - {color: green, hue: [55, 75], saturation: [120, 255], value: [40, 255]}
  - {color: blue, hue: [100, 125], saturation: [120, 255], value: [40, 255]}
