<library path="lib/libscene_objects_plugins">
  <class name="DetectedObject" type="scene_objects_plugins::DetectedObjectType" base_class_type="scene_objects_plugins::SceneObjectType">
    <description>One stable persistent detection chosen by class and rule (nearest, most_confident, leftmost, rightmost).</description>
  </class>
  <class name="CompositeFrame" type="scene_objects_plugins::CompositeFrameType" base_class_type="scene_objects_plugins::SceneObjectType">
    <description>A frame from two frames: approach (x from A toward B, short of B) or hybrid (position of A, orientation of B).</description>
  </class>
</library>
