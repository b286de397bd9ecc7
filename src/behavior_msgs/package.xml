<?xml version="1.0"?>
<package format="2">
  <name>behavior_msgs</name>
  <version>0.1.0</version>
  <description>Every message and service shared between the behavior executor, operators, the controller and the simulator.</description>
  <maintainer email="dev@example.com">Behavior team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
