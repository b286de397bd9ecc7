<library path="lib/librviz_behavior_panel">
  <class name="rviz_behavior_panel/BehaviorTree" type="rviz_behavior_panel::BehaviorPanel" base_class_type="rviz::Panel">
    <description>The robot's behavior tree, live: status, execution controls, node inspector and structure editing.</description>
  </class>
  <class name="rviz_behavior_panel/Scene" type="rviz_behavior_panel::ScenePanel" base_class_type="rviz::Panel">
    <description>The robot's behavior scene: its objects and persistent detections, with set up, freeze, unfreeze, delete and clear through the robot's validated edit service.</description>
  </class>
  <class name="rviz_behavior_panel/Replay" type="rviz_behavior_panel::ReplayPanel" base_class_type="rviz::Panel">
    <description>A recorded run played back read-only (behavior_cli replay BAG): a timeline to scrub, step and pause, and the replayed tree.</description>
  </class>
</library>
