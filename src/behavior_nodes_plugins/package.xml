<?xml version="1.0"?>
<package format="2">
  <name>behavior_nodes_plugins</name>
  <version>0.1.0</version>
  <description>Behavior node types as pluginlib plugins: control nodes (Sequence, Fallback, Goto, Checkpoint, Wait) and the action nodes that command the whole-body controller (WalkAction, ArmAction, ScrewPrimitiveAction, HandAction, NeckAction, SpineAction, PelvisAction, LegAction).</description>
  <maintainer email="dev@example.com">Behavior team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>behavior_core</depend>
  <depend>behavior_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>eigen</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <behavior_core plugin="${prefix}/behavior_nodes_plugins.xml"/>
  </export>
</package>
