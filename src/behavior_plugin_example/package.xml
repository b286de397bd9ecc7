<?xml version="1.0"?>
<package format="2">
  <name>behavior_plugin_example</name>
  <version>0.1.0</version>
  <description>A node type added from outside behavior_core, as a plugin author would: one header, one source, one plugin XML line. Its test proves the type loads by name.</description>
  <maintainer email="dev@example.com">Behavior team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>behavior_core</depend>
  <depend>pluginlib</depend>
  <test_depend>rosunit</test_depend>
  <export>
    <behavior_core plugin="${prefix}/plugins.xml"/>
  </export>
</package>
