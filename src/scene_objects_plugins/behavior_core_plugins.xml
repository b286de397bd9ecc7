<library path="lib/libscene_objects_plugins">
  <class name="SceneAction" type="scene_objects_plugins::SceneActionType" base_class_type="behavior_core::NodeType">
    <description>Set up, freeze, unfreeze or delete a behavior scene object, or clear the scene.</description>
  </class>
  <class name="ShapeContainsCondition" type="scene_objects_plugins::ShapeContainsConditionType" base_class_type="behavior_core::NodeType">
    <description>Succeeds when the camera's points inside a sphere, capsule or box posed in a frame are within a count (and mean HSV) range.</description>
  </class>
  <class name="ObjectStableCondition" type="scene_objects_plugins::ObjectStableConditionType" base_class_type="behavior_core::NodeType">
    <description>Succeeds when a behavior scene object exists and has been fresh (or frozen) for at least minStableSeconds.</description>
  </class>
  <class name="RegionClearCondition" type="scene_objects_plugins::RegionClearConditionType" base_class_type="behavior_core::NodeType">
    <description>Succeeds when a sphere, capsule or box posed in a frame holds at most maxOccupiedVoxels occupied voxels of the scene's occupancy map.</description>
  </class>
  <class name="DoorRoute" type="scene_objects_plugins::DoorRouteType" base_class_type="behavior_core::NodeType">
    <description>Routes a door traversal: makes the node for the door the DoorFrame perceives (right or left hinge, pull or push) next.</description>
  </class>
</library>
<library path="lib/libscene_objects_ros">
  <class name="scene_objects_plugins/RosScene" type="scene_objects_plugins::RosSceneProvider" base_class_type="behavior_core::SceneProvider">
    <description>The behavior scene fed by the head camera's detections and point cloud, published on tf2 as scene/NAME.</description>
  </class>
</library>
