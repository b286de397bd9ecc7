<library path="lib/librviz_behavior_panel">
  <class name="rviz_behavior_panel/BehaviorTree" type="rviz_behavior_panel::BehaviorPanel" base_class_type="rviz::Panel">
    <description>The robot's behavior tree, live: status, execution controls, node inspector and structure editing.</description>
  </class>
</library>
