<?xml version="1.0"?>
<package format="2">
  <name>rviz_behavior_panel</name>
  <version>0.1.0</version>
  <description>
    rviz operator interface for the behavior executor: a panel that shows the robot's live tree (status, leaf
    indices, file roots), drives execution, edits fields through generated editors (CRDT writes) and edits the
    tree's structure through the executor's services. Everything goes through behavior_core's OperatorReplica.
  </description>
  <maintainer email="dev@example.com">Behavior team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>behavior_core</depend>
  <depend>behavior_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>interactive_markers</depend>
  <depend>roscpp</depend>
  <depend>rviz</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>behavior_nodes_plugins</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>scene_objects_plugins</test_depend>
  <test_depend>rosunit</test_depend>
  <export>
    <rviz plugin="${prefix}/plugin_description.xml"/>
  </export>
</package>
