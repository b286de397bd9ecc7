<?xml version="1.0"?>
<package format="2">
  <name>integration_tests</name>
  <version>0.1.0</version>
  <description>Workspace-level integration tests: behavior files run by the executor through the action
    nodes, the whole-body controller and the simulator, all real.</description>
  <maintainer email="team@example.com">team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>behavior_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>behavior_core</exec_depend>
  <exec_depend>behavior_nodes_plugins</exec_depend>
  <exec_depend>humanoid_wbc</exec_depend>
  <exec_depend>bullet_sim</exec_depend>
  <exec_depend>scene_objects_plugins</exec_depend>
  <test_depend>rostest</test_depend>
</package>
