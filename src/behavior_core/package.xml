<?xml version="1.0"?>
<package format="2">
  <name>behavior_core</name>
  <version>0.1.0</version>
  <description>
    The behavior model (definitions, runtime states, field declarations), the tree executor with the
    paper's execution semantics, JSON persistence, plugin interfaces for node types, and behavior_tool.
    The core library does not include ros/ros.h.
  </description>
  <maintainer email="dev@example.com">Behavior team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>pluginlib</depend>
  <depend>roslib</depend>
  <depend>behavior_msgs</depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>rosbag</depend>
  <depend>rosbag_storage</depend>
  <depend>topic_tools</depend>
  <depend>tf2_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
</package>
