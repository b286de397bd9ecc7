<library path="lib/libscene_objects_plugins">
  <class name="DetectedObject" type="scene_objects_plugins::DetectedObjectType" base_class_type="scene_objects_plugins::SceneObjectType">
    <description>One stable persistent detection chosen by class and rule (nearest, most_confident, leftmost, rightmost).</description>
  </class>
  <class name="CompositeFrame" type="scene_objects_plugins::CompositeFrameType" base_class_type="scene_objects_plugins::SceneObjectType">
    <description>A frame from two frames: approach (x from A toward B, short of B) or hybrid (position of A, orientation of B).</description>
  </class>
  <class name="ApproachTable" type="scene_objects_plugins::ApproachTableType" base_class_type="scene_objects_plugins::SceneObjectType">
    <description>A table's near edge from the point cloud and the feet (two capsules stepped forward): a frame on the floor squared to it.</description>
  </class>
  <class name="Door" type="scene_objects_plugins::DoorType" base_class_type="scene_objects_plugins::SceneObjectType">
    <description>A door panel and its mechanism from their detections' depth points: the panel face by RANSAC (PCL), frames at the mechanism, the hinge and the panel, and the hinge side.</description>
  </class>
  <class name="DoorFrame" type="scene_objects_plugins::DoorFrameType" base_class_type="scene_objects_plugins::SceneObjectType">
    <description>The frame around a Door: the latch-side post by a capsule swept about the hinge, the doorway's frame, the open angle, and push or pull (the swing's side when open, the recess when closed).</description>
  </class>
</library>
