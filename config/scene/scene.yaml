# The behavior scene's parameters (scene_objects_plugins/RosScene), loaded under ~scene by
# behavior_core/launch/executor.launch when scene_plugin is set. Defaults are the paper's.
detection_topics: [/head_camera/detections, /head_camera/hsv_detections]  # one per detector on this camera
cloud_topic: /head_camera/points  # organized, the detections' image size
world_frame: world
publish_rate: 20.0          # Hz: tf2 frames scene/<name> (each perception sent once)
min_mask_points: 5          # depth points under a mask, at least, for a centroid
# Persistent detections
match_distance: 0.5         # m: same class within this distance is the same detection
history_window: 2.0         # s of history; a detection not seen for this long is lost
position_alpha: 0.5         # weight of a new centroid in the filtered position
stable_frequency: 1.0       # Hz over the window, at least, to be stable
stable_confidence: 0.25     # mean confidence over the window, at least, to be stable
# Occupancy (OctoMap): each cloud marks the voxels its rays end in and clears occupied voxels its
# rays pass through; RegionClearCondition counts occupied voxels in a shape. Published for rviz as
# a cube list on ~scene/occupancy.
occupancy:
  enabled: true
  resolution: 0.05          # m, voxel edge
  max_range: 4.0            # m: farther points neither mark nor clear
  pixel_step: 1             # every n-th pixel of every n-th row
  clearing_margin: 0.1      # m a ray must reach behind an occupied voxel to clear it
  keep_radius: 8.0          # m around the camera; farther voxels are dropped
